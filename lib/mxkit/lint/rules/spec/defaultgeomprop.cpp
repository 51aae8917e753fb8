// spec/defaultgeomprop: a defaultgeomprop that MaterialX cannot apply.
#include "mxkit/lint/rules/spec/spec_geomprop.h"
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
    spec::forEachDefaultGeomProp(context, [&](const Element& e, const Element& parent, const Attribute& geomprop) {
        if (!spec::takesDefaultGeomProp(e, parent)) return;  // spec/defaultgeomprop-ignored
        std::string name(e.name());
        const Element* def = findGeomPropDef(context, geomprop.value);
        std::string_view type = e.type();
        if (!def) {
            findings.add(e, "defaultgeomprop '" + geomprop.value + "' names no geompropdef", &geomprop.location);
        } else if (type != "vector2" && type != "vector3" && type != "vector4" && type != "float" && type != "color3" &&
                   type != "color4" && type != "integer") {
            findings.add(e, "defaultgeomprop on '" + name + "', " + withArticle(type) + ": geometric properties are numeric",
                         &geomprop.location);
        } else if (def->type() != type) {
            findings.add(e, "defaultgeomprop '" + geomprop.value + "' is " + withArticle(def->type()) + " but input '" + name +
                                "' is " + withArticle(type), &geomprop.location);
        }
    });
}

const RuleRegistration registration{{
    "spec/defaultgeomprop", Severity::Error,
    "A defaultgeomprop cannot be applied",
    "Reports a defaultgeomprop attribute of a nodedef's or nodegraph's input that names no geompropdef of the "
    "document or libraries, or that is on an input whose type is not numeric or differs from the "
    "geompropdef's. (One anywhere else is spec/defaultgeomprop-ignored's, an input with both a value and a "
    "defaultgeomprop spec/defaultgeomprop-value's.)",
    "defaultgeomprop says which geometric stream (UV0, Nworld, Pobject, ...) feeds an unconnected input. "
    "MaterialX rejects unknown names (\"Invalid defaultgeomprop string\"); a type mismatch reads the wrong "
    "data.",
    R"xml(<nodedef name="ND_tex" node="tex">
  <input name="texcoord" type="vector2" defaultgeomprop="UV9"/>
  <output name="out" type="color3"/>
</nodedef>)xml",
    "Name a geompropdef of the right type (UV0 for vector2 texture coordinates).",
    check}};

}  // namespace
}  // namespace mxkit::lint
