// spec/unknown-unit: unit or unittype naming nothing the unitdefs declare.
#include <map>
#include <set>

#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    const Definitions& definitions = *context.definitions;
    std::set<std::string, std::less<>> unitTypes;
    for (const Element* t : definitions.elements("unittypedef")) unitTypes.emplace(t->name());
    std::map<std::string, std::set<std::string, std::less<>>, std::less<>> unitsByType;
    std::set<std::string, std::less<>> allUnits;
    for (const Element* def : definitions.elements("unitdef"))
        for (const Element* unit : def->childElements("unit")) {
            unitsByType[std::string(def->attribute("unittype"))].emplace(unit->name());
            allUnits.emplace(unit->name());
        }
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>& ancestry) {
        if (e.is("unitdef") || e.is("unit") || e.is("unittypedef")) return;
        const Attribute* unittype = e.findAttribute("unittype");
        if (unittype && !unittype->value.empty() && !unitTypes.count(unittype->value)) {
            findings.add(e, "unit type '" + unittype->value + "' has no unittypedef", &unittype->location);
            return;
        }
        const Attribute* unit = e.findAttribute("unit");
        if (!unit || unit->value.empty()) return;
        std::string type = unittype ? unittype->value : std::string();
        // A node's input takes the unit type its nodedef declares for it.
        if (type.empty() && !ancestry.empty()) {
            NodeDefResolution r = definitions.resolveNodeDef(*ancestry.back());
            if (r.nodedef)
                for (const PortDef& p : definitions.allInputs(*r.nodedef))
                    if (p.name == e.name() && p.element) type = std::string(p.element->attribute("unittype"));
        }
        bool known = type.empty() ? allUnits.count(unit->value) > 0
                                  : unitsByType.count(type) && unitsByType[type].count(unit->value);
        if (!known)
            findings.add(e, "unit '" + unit->value + "' is not a unit of " +
                                (type.empty() ? std::string("any unitdef") : "unit type '" + type + "'"),
                         &unit->location);
    });
}

const RuleRegistration registration{{
    "spec/unknown-unit", Severity::Error,
    "A unit or unit type is not declared",
    "Reports a unittype attribute naming no unittypedef, and a unit attribute naming no unit of that unit "
    "type's unitdefs (the document's and the libraries'; stdlib declares distance and angle). For a node's "
    "input without unittype, the unit type its nodedef declares for the input is used.",
    "Unit conversion looks the unit up in the unitdefs; an unknown one is not converted, or fails. MaterialX "
    "rejects it (\"Unit type definition does not exist in document\", \"Unit definition does not exist in "
    "document\").",
    R"xml(<input name="scale" type="float" value="2" unittype="distance" unit="metre"/>)xml",
    "Use a declared unit (meter, centimeter, inch, ... for distance; degree, radian for angle), or declare "
    "it in a unitdef.",
    check}};

}  // namespace
}  // namespace mxkit::lint
