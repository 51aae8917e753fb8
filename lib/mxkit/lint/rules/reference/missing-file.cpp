// reference/missing-file: a filename input that resolves to no file.
#include "mxkit/lint/context.h"
#include "mxkit/semantics/file_reference.h"

namespace mxkit::lint {
namespace {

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
        // The one reading of a filename every tool shares: the tiles found here are the ones a bake samples.
        FileReference ref = resolveFileReference(path, *context.searchPath, {}, context.raw->path());
        // Unresolved [interfacetoken]s, host tokens ({frame}) and per-object geometry tokens are the
        // renderer's to supply; URIs are not local files.
        if (!ref.local() || ref.found()) return;
        const std::string& name = ref.resolved;
        std::string shown = name == value->value ? "'" + name + "'" : "'" + value->value + "' (resolved: '" + name + "')";
        findings.add(e, "file " + shown + (ref.kind == FileReference::Kind::Tiles ? ": no UDIM tile 1001-1100 exists" : " does not exist") +
                            " (looked beside the document and on the search path)",
                     &value->location);
    });
}

const RuleRegistration registration{{
    "reference/missing-file", Severity::Warning,
    "A filename input names a file that does not exist",
    "Reports a filename input whose value, resolved as the specification says (fileprefix, [interfacetoken]s; "
    "lib/mxkit/semantics/file_reference.h), names no file relative to the document or on the search path. A <UDIM> or "
    "<UVTILE> filename is reported when none of the tiles 1001-1100 exists. Values with unresolved interface "
    "tokens, host tokens ({frame}) or other geometry tokens (<geomname>) are not checked, nor nodedef defaults. URIs are "
    "not local files and are not reported. Unknown colour spaces are spec/unknown-colorspace.",
    "The renderer shows a missing-texture colour or fails the render; packaging (mxflatten) cannot copy the file.",
    R"xml(<image name="albedo" type="color3"> <input name="file" type="filename" value="textures/missing.png"/> </image>)xml",
    "Correct the path or fileprefix, add the file, or add its folder to the search path (--path).",
    check}};

}  // namespace
}  // namespace mxkit::lint
