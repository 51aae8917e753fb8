// reference/missing-file: a filename input that resolves to no file.
#include "mxkit/lint/context.h"
#include "mxkit/resolve/filename.h"

namespace mxkit::lint {
namespace {

// Whether some tile 1001-1100 of a <UDIM> filename exists.
bool anyTileExists(const std::string& filename, const LintContext& context) {
    for (int udim = 1001; udim <= 1100; ++udim) {
        SubstitutionContext tile;
        tile.udim = udim;
        if (locateFile(substituteFilename(filename, tile).text, context.raw->path(), *context.searchPath)) return true;
    }
    return false;
}

// "https://...", "cmsscheme:...": a URI names something other than a local file (a drive letter is no scheme).
bool isUri(const std::string& s) {
    std::size_t colon = s.find(':');
    if (colon == std::string::npos || colon < 2 || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
    for (std::size_t i = 1; i < colon; ++i)
        if (!std::isalnum(static_cast<unsigned char>(s[i])) && s[i] != '+' && s[i] != '.' && s[i] != '-') return false;
    return true;
}

void check(const LintContext& context, Findings& findings) {
    const Element& root = context.raw->root;
    forEachElement(root, [&](const Element& e, const std::vector<const Element*>& ancestry) {
        if (!e.is("input") || e.type() != "filename") return;
        const Attribute* value = e.findAttribute("value");
        if (!value || value->value.empty()) return;
        // A nodedef's default is resolved where the node is used, not here.
        for (const Element* a : ancestry)
            if (a->is("nodedef")) return;
        ElementPath path{&root};
        path.insert(path.end(), ancestry.begin(), ancestry.end());
        path.push_back(&e);
        SubstitutionResult resolved = resolveFilenameValue(path);
        // Unresolved [interfacetoken]s and host tokens ({frame}) are the renderer's to supply.
        if (!resolved.unresolved.empty() || hasHostToken(resolved.text)) return;
        const std::string& name = resolved.text;
        if (isUri(name) || isUri(value->value)) return;
        bool found;
        if (name.find("<UDIM>") != std::string::npos) {
            found = anyTileExists(name, context);
        } else if (hasGeometryToken(name)) {
            return;  // <UVTILE> and geometry names vary per object
        } else {
            found = locateFile(name, context.raw->path(), *context.searchPath).has_value();
        }
        if (found) return;
        std::string shown = name == value->value ? "'" + name + "'" : "'" + value->value + "' (resolved: '" + name + "')";
        findings.add(e, "file " + shown + (name.find("<UDIM>") != std::string::npos ? ": no UDIM tile 1001-1100 exists" : " does not exist") +
                            " (looked beside the document and on the search path)",
                     &value->location);
    });
}

const RuleRegistration registration{{
    "reference/missing-file", Severity::Warning,
    "A filename input names a file that does not exist",
    "Reports a filename input whose value, resolved as the specification says (fileprefix, [interfacetoken]s; "
    "lib/mxkit/resolve/filename.h), names no file relative to the document or on the search path. A <UDIM> "
    "filename is reported when none of the tiles 1001-1100 exists. Values with unresolved interface tokens, "
    "host tokens ({frame}) or other geometry tokens (<UVTILE>) are not checked, nor nodedef defaults. URIs are "
    "not local files and are not reported. Unknown colour spaces are spec/unknown-colorspace.",
    "The renderer shows a missing-texture colour or fails the render; packaging (mxflatten) cannot copy the file.",
    R"xml(<image name="albedo" type="color3"> <input name="file" type="filename" value="textures/missing.png"/> </image>)xml",
    "Correct the path or fileprefix, add the file, or add its folder to the search path (--path).",
    check}};

}  // namespace
}  // namespace mxkit::lint
