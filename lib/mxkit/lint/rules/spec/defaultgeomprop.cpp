// spec/defaultgeomprop: a defaultgeomprop that MaterialX cannot apply.
#include "mxkit/lint/context.h"
#include "mxkit/model/wording.h"

namespace mxkit::lint {
namespace {

const Element* findGeomPropDef(const LintContext& context, std::string_view name) {
    for (const Element& e : context.document->root.children)
        if (e.isElement() && e.is("geompropdef") && e.name() == name) return &e;
    const Element* e = context.definitions->element(name);
    return e && e->is("geompropdef") ? e : nullptr;
}

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>& ancestry) {
        const Attribute* geomprop = e.findAttribute("defaultgeomprop");
        if (!geomprop || ancestry.empty()) return;
        const Element& parent = *ancestry.back();
        std::string name(e.name());
        if (!e.is("input") || (!parent.is("nodedef") && !parent.is("nodegraph"))) {
            findings.add(e, "defaultgeomprop on '" + name + "', which is not an input of a nodedef or nodegraph: it has no effect",
                         &geomprop->location);
            return;
        }
        const Element* def = findGeomPropDef(context, geomprop->value);
        std::string_view type = e.type();
        if (!def) {
            findings.add(e, "defaultgeomprop '" + geomprop->value + "' names no geompropdef", &geomprop->location);
        } else if (type != "vector2" && type != "vector3" && type != "vector4" && type != "float" && type != "color3" &&
                   type != "color4" && type != "integer") {
            findings.add(e, "defaultgeomprop on '" + name + "', " + withArticle(type) + ": geometric properties are numeric",
                         &geomprop->location);
        } else if (def->type() != type) {
            findings.add(e, "defaultgeomprop '" + geomprop->value + "' is " + withArticle(def->type()) + " but input '" + name +
                                "' is " + withArticle(type), &geomprop->location);
        }
    });
}

const RuleRegistration registration{{
    "spec/defaultgeomprop", Severity::Error,
    "A defaultgeomprop cannot be applied",
    "Reports a defaultgeomprop attribute on anything but an input of a nodedef or nodegraph, one that names no "
    "geompropdef of the document or libraries, one on an input whose type is not numeric or differs from the "
    "geompropdef's. (An input with both a value and a defaultgeomprop is spec/defaultgeomprop-value's.)",
    "defaultgeomprop says which geometric stream (UV0, Nworld, Pobject, ...) feeds an unconnected input. "
    "MaterialX rejects it elsewhere and for unknown names (\"Invalid defaultgeomprop ...\"); a type "
    "mismatch reads the wrong data.",
    R"xml(<nodedef name="ND_tex" node="tex">
  <input name="texcoord" type="vector2" defaultgeomprop="UV9"/>
  <output name="out" type="color3"/>
</nodedef>)xml",
    "Name a geompropdef of the right type (UV0 for vector2 texture coordinates).",
    check}};

}  // namespace
}  // namespace mxkit::lint
