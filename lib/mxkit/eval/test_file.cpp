#include "mxkit/eval/test_file.h"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mxkit/eval/compiler.h"
#include "mxkit/io/reader.h"
#include "mxkit/model/value.h"
#include "mxkit/resolve/loader.h"

namespace mxkit::eval {
namespace {

using nlohmann::json;

class Reader {
public:
    Reader(const std::filesystem::path& path, std::string text) : path_(path), text_(std::move(text)), lines_(text_),
          file_(std::make_shared<const std::string>(path.string())) {}

    TestFile run();

private:
    SourceLocation at(std::size_t offset) const {
        LineTable::Position p = lines_.locate(offset);
        return SourceLocation{file_, p.line, p.column};
    }
    void error(const std::string& message, const SourceLocation& where) {
        result_.diagnostics.push_back(Diagnostic{Severity::Error, "test/schema", message, where, {}});
    }
    // Where the n-th test object starts in the text, for messages: the n-th '{' after "tests".
    SourceLocation caseLocation(std::size_t index) const;
    bool numbers(const json& j, std::size_t count, const char* what, std::vector<float>& out, const SourceLocation& where);
    void readCase(const json& j, std::size_t index, const std::string& defaultDocument);

    std::filesystem::path path_;
    std::string text_;
    LineTable lines_;
    std::shared_ptr<const std::string> file_;
    TestFile result_;
};

SourceLocation Reader::caseLocation(std::size_t index) const {
    std::size_t pos = text_.find("\"tests\"");
    if (pos == std::string::npos) return at(0);
    pos = text_.find('[', pos);
    // Count top-level objects of the array (braces inside strings are rare in test files; good enough for
    // pointing at a case).
    int depth = 0;
    std::size_t seen = 0;
    for (std::size_t i = pos + 1; i < text_.size(); ++i) {
        char c = text_[i];
        if (c == '{') {
            if (depth == 0 && seen++ == index) return at(i);
            ++depth;
        } else if (c == '}') {
            --depth;
        } else if (c == ']' && depth == 0) {
            break;
        }
    }
    return at(pos);
}

bool Reader::numbers(const json& j, std::size_t count, const char* what, std::vector<float>& out, const SourceLocation& where) {
    out.clear();
    if (j.is_number()) {
        out.push_back(j.get<float>());
    } else if (j.is_array()) {
        for (const json& v : j) {
            if (!v.is_number()) {
                error(std::string("'") + what + "' must hold numbers", where);
                return false;
            }
            out.push_back(v.get<float>());
        }
    } else if (j.is_boolean()) {
        out.push_back(j.get<bool>() ? 1.0f : 0.0f);
    } else {
        error(std::string("'") + what + "' must be a number or an array of numbers", where);
        return false;
    }
    if (count && out.size() != count) {
        error(std::string("'") + what + "' needs " + std::to_string(count) + " numbers, got " + std::to_string(out.size()), where);
        return false;
    }
    return true;
}

void Reader::readCase(const json& j, std::size_t index, const std::string& defaultDocument) {
    SourceLocation where = caseLocation(index);
    if (!j.is_object()) {
        error("each test must be an object", where);
        return;
    }
    static const char* known[] = {"name", "document", "element", "output", "context", "set", "expected", "tolerance"};
    for (auto it = j.begin(); it != j.end(); ++it) {
        bool ok = false;
        for (const char* k : known) ok = ok || it.key() == k;
        if (!ok) error("unknown key '" + it.key() + "' in a test", where);
    }
    TestCase c;
    c.location = where;
    c.name = j.value("name", "test " + std::to_string(index + 1));
    std::string document = j.contains("document") && j["document"].is_string() ? j["document"].get<std::string>() : defaultDocument;
    if (document.empty()) {
        error("test '" + c.name + "' names no document (give \"document\" in the test or at the top)", where);
        return;
    }
    c.document = (path_.parent_path() / document).lexically_normal();
    if (!j.contains("element") || !j["element"].is_string()) {
        error("test '" + c.name + "' needs \"element\": the name path to evaluate", where);
        return;
    }
    c.element = j["element"].get<std::string>();
    if (j.contains("output")) {
        if (!j["output"].is_string()) return error("\"output\" must be a string", where);
        c.output = j["output"].get<std::string>();
    }
    if (j.contains("context")) {
        const json& ctx = j["context"];
        if (!ctx.is_object()) return error("\"context\" must be an object", where);
        std::vector<float> v;
        for (auto it = ctx.begin(); it != ctx.end(); ++it) {
            const std::string& k = it.key();
            if (k == "uv") { if (!numbers(*it, 2, "uv", v, where)) return; c.point.uv = {v[0], v[1]}; }
            else if (k == "position") { if (!numbers(*it, 3, "position", v, where)) return; c.point.position = std::array<float, 3>{v[0], v[1], v[2]}; }
            else if (k == "normal") { if (!numbers(*it, 3, "normal", v, where)) return; c.point.normal = {v[0], v[1], v[2]}; }
            else if (k == "tangent") { if (!numbers(*it, 3, "tangent", v, where)) return; c.point.tangent = {v[0], v[1], v[2]}; }
            else if (k == "bitangent") { if (!numbers(*it, 3, "bitangent", v, where)) return; c.point.bitangent = {v[0], v[1], v[2]}; }
            else if (k == "frame") { if (!numbers(*it, 1, "frame", v, where)) return; c.point.frame = v[0]; }
            else if (k == "time") { if (!numbers(*it, 1, "time", v, where)) return; c.point.time = v[0]; }
            else return error("unknown key '" + k + "' in \"context\"", where);
        }
    }
    if (j.contains("set")) {
        const json& set = j["set"];
        if (!set.is_object()) return error("\"set\" must map \"NODE.INPUT\" to a value string", where);
        for (auto it = set.begin(); it != set.end(); ++it) {
            if (!it->is_string()) return error("the value of \"" + it.key() + "\" in \"set\" must be a string", where);
            auto o = parseInputOverride(it.key() + "=" + it->get<std::string>());
            if (!o) return error("\"" + it.key() + "\" in \"set\" is not NODE.INPUT", where);
            c.overrides.push_back(*o);
        }
    }
    if (!j.contains("expected")) return error("test '" + c.name + "' needs \"expected\"", where);
    if (!numbers(j["expected"], 0, "expected", c.expected, where)) return;
    if (j.contains("tolerance")) {
        if (!j["tolerance"].is_number() || j["tolerance"].get<double>() < 0)
            return error("\"tolerance\" must be a number >= 0", where);
        c.tolerance = j["tolerance"].get<float>();
    }
    result_.cases.push_back(std::move(c));
}

TestFile Reader::run() {
    json root;
    try {
        root = json::parse(text_);
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        // nlohmann's message starts with "[json.exception.parse_error.101] parse error at line L, column C: "
        std::size_t colon = what.find(": ", what.find("column"));
        error("malformed JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2)),
              at(e.byte > 0 ? e.byte - 1 : 0));
        return std::move(result_);
    }
    if (!root.is_object()) {
        error("a test file is a JSON object with \"tests\"", at(0));
        return std::move(result_);
    }
    for (auto it = root.begin(); it != root.end(); ++it)
        if (it.key() != "document" && it.key() != "tests" && it.key() != "$schema" && it.key() != "description")
            error("unknown key '" + it.key() + "' at the top of the test file", at(0));
    std::string defaultDocument = root.contains("document") && root["document"].is_string() ? root["document"].get<std::string>() : "";
    if (!root.contains("tests") || !root["tests"].is_array()) {
        error("the test file has no \"tests\" array", at(0));
        return std::move(result_);
    }
    std::size_t index = 0;
    for (const json& j : root["tests"]) readCase(j, index++, defaultDocument);
    return std::move(result_);
}

}  // namespace

TestFile readTestFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        TestFile f;
        f.diagnostics.push_back(Diagnostic{Severity::Error, "io/unreadable", "cannot read the test file",
                                           SourceLocation{std::make_shared<const std::string>(path.string()), 0, 0}, {}});
        return f;
    }
    std::stringstream text;
    text << in.rdbuf();
    return Reader(path, text.str()).run();
}

TestOutcome runTestCase(const TestCase& testCase, const SearchPath& searchPath, const LookupFactory& lookup) {
    TestOutcome outcome;
    LoadResult loaded = loadDocument(testCase.document, searchPath);
    if (!loaded.document || hasErrors(loaded.diagnostics)) {
        for (const Diagnostic& d : loaded.diagnostics)
            if (d.severity == Severity::Error) {
                outcome.message = formatDiagnostic(d);
                break;
            }
        return outcome;
    }
    Document& doc = *loaded.document;
    std::unique_ptr<DefinitionLookup> definitions = lookup(doc);
    for (const InputOverride& o : testCase.overrides) {
        if (auto problem = applyInputOverride(doc, o, *definitions)) {
            outcome.message = formatDiagnostic(*problem);
            return outcome;
        }
    }
    CompileOptions options;
    options.searchPath = &searchPath;
    CompileResult compiled = compile(doc, testCase.element, testCase.output, *definitions, options);
    if (!compiled.program) {
        for (const Diagnostic& d : compiled.diagnostics)
            if (d.severity == Severity::Error) {
                outcome.message = formatDiagnostic(d);
                break;
            }
        return outcome;
    }
    if (compiled.program->outputs.size() != 1) {
        outcome.message = "'" + testCase.element + "' has " + std::to_string(compiled.program->outputs.size()) +
                          " outputs: name one with \"output\"";
        return outcome;
    }
    outcome.actual = evaluateAt(*compiled.program, testCase.point)[0];
    if (outcome.actual.size() != testCase.expected.size()) {
        outcome.message = "expected " + std::to_string(testCase.expected.size()) + " components, the value has " +
                          std::to_string(outcome.actual.size());
        return outcome;
    }
    for (std::size_t i = 0; i < outcome.actual.size(); ++i) {
        float a = outcome.actual[i], e = testCase.expected[i];
        if (!(std::fabs(a - e) <= testCase.tolerance)) {  // NaN fails too
            outcome.message = "component " + std::to_string(i + 1) + " is " + std::to_string(a) + ", expected " +
                              std::to_string(e) + " (tolerance " + std::to_string(testCase.tolerance) + ")";
            return outcome;
        }
    }
    outcome.passed = true;
    return outcome;
}

}  // namespace mxkit::eval
