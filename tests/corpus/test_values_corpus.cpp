// Every typed value the official MaterialX corpus writes on an <input>, <output>, <token> or <member> parses
// with the type it declares, against the standard library's typedefs and the document's own.
#include <doctest/doctest.h>

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

#include "corpus.h"
#include "mxkit/io/reader.h"
#include "mxkit/model/types.h"
#include "mxkit/model/value.h"

using namespace mxkit;

namespace {

void collectTypeDefs(const Element& element, TypeTable& types) {
    for (const Element* typedefElement : element.childElements("typedef")) {
        TypeDef def;
        def.name = std::string(typedefElement->name());
        def.semantic = typedefElement->hasAttribute("semantic") ? std::string(typedefElement->attribute("semantic"))
                                                                : "default";
        def.inherit = std::string(typedefElement->attribute("inherit"));
        def.location = typedefElement->location;
        for (const Element* member : typedefElement->childElements("member"))
            def.members.push_back({std::string(member->name()), std::string(member->type()),
                                   std::string(member->attribute("value"))});
        types.add(std::move(def));
    }
}

// enumvalues lists values of the element's base type, so a float input's enumvalues is a floatarray.
std::string enumValuesType(std::string_view type) {
    std::string array = std::string(type) + "array";
    return builtinType(array) ? array : std::string();
}

// Values in the corpus that are not valid MaterialX 1.39, by file (below materialx/) and line. Each must
// still fail: when the corpus or the parser changes, this list has to be looked at again.
struct KnownInvalid {
    const char* file;
    std::set<std::uint32_t> lines;
    const char* why;
};
// (Components separated by spaces, as in surface_ops.mtlx, tiledimage_unit.mtlx and chiang_hair's "1 1,1",
// are valid: MaterialX splits vector values at commas and spaces alike.)
const KnownInvalid kKnownInvalid[] = {
    // "0.5.0" in a matrix44: a typo for 0.5 or 0.0.
    {"resources/Materials/TestSuite/stdlib/math/vector_math.mtlx", {103}, "matrix44 component '0.5.0'"},
    // color2 was a type of MaterialX 1.36 and is gone since 1.37; this file tests upgrading 1.36 documents.
    {"resources/Materials/TestSuite/stdlib/upgrade/syntax_1_36.mtlx", {53, 54, 155}, "color2, a 1.36 type"},
};

struct Tally {
    std::size_t parsed = 0;
    std::size_t failed = 0;
    std::size_t knownFailed = 0;
    std::set<std::pair<std::string, std::uint32_t>> knownSeen;
};

const KnownInvalid* knownInvalid(const std::string& file, std::uint32_t line) {
    for (const KnownInvalid& known : kKnownInvalid)
        if (file == known.file && known.lines.count(line)) return &known;
    return nullptr;
}

void checkValues(const Element& element, const std::string& file, const TypeTable& types, Tally& tally) {
    static const std::set<std::string, std::less<>> kTyped = {"input", "output", "token", "member"};
    if (element.isElement() && kTyped.count(element.category) && element.hasAttribute("type")) {
        std::string_view type = element.type();
        const std::pair<const char*, std::string> attributes[] = {
            {"value", std::string(type)},
            {"uimin", std::string(type)},
            {"uimax", std::string(type)},
            {"uisoftmin", std::string(type)},
            {"uisoftmax", std::string(type)},
            {"enumvalues", enumValuesType(type)},
        };
        for (const auto& [name, asType] : attributes) {
            const Attribute* attribute = element.findAttribute(name);
            if (!attribute || asType.empty()) continue;
            ValueResult r = parseValue(asType, attribute->value, &types);
            ++tally.parsed;
            if (r) continue;
            if (knownInvalid(file, attribute->location.line)) {
                ++tally.knownFailed;
                tally.knownSeen.insert({file, attribute->location.line});
                continue;
            }
            ++tally.failed;
            CHECK_MESSAGE(r, attribute->location.str() << ": " << std::string(name) << "=\"" << attribute->value
                                                       << "\" as " << asType << ": " << r.error->message);
        }
    }
    for (const Element& child : element.children) checkValues(child, file, types, tally);
}

}  // namespace

TEST_CASE("every typed value in the corpus parses") {
    // The shader types come from stdlib; the closure types (BSDF, EDF, VDF) that test documents give empty
    // values come from pbrlib. Every library's typedefs together are what a document is read against.
    TypeTable libraryTypes;
    for (const auto& file : corpusDocuments("materialx/libraries")) {
        ReadResult library = readDocumentFromFile(file);
        REQUIRE(library.document);
        collectTypeDefs(library.document->root, libraryTypes);
    }
    REQUIRE(libraryTypes.find("surfaceshader"));
    REQUIRE(libraryTypes.find("EDF"));

    Tally tally;
    std::size_t documents = 0;
    for (const auto& file : corpusDocuments("materialx")) {
        CAPTURE(file.string());
        ReadResult read = readDocumentFromFile(file);
        REQUIRE(read.document);
        TypeTable types = libraryTypes;
        collectTypeDefs(read.document->root, types);
        std::string relative = std::filesystem::relative(file, corpusRoot() / "materialx").generic_string();
        checkValues(read.document->root, relative, types, tally);
        ++documents;
    }
    MESSAGE("parsed " << tally.parsed << " values in " << documents << " documents: " << tally.knownFailed
                      << " known invalid, " << tally.failed << " unexpected failures");
    CHECK(tally.parsed > 7000);  // 7085 when this test was written
    for (const KnownInvalid& known : kKnownInvalid)
        for (std::uint32_t line : known.lines)
            CHECK_MESSAGE(tally.knownSeen.count({known.file, line}),
                          std::string(known.file) << ":" << line << " (" << std::string(known.why)
                                                  << ") is listed as invalid but parsed");
}
