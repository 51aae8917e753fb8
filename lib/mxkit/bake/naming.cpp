#include "mxkit/bake/naming.h"

#include <array>

namespace mxkit::bake {

namespace {

enum class Variable { Material, Input, Udim, Ext, Dollar, Unknown };

// The variable starting at text[at] (just after a '$'), and its length.
Variable variableAt(std::string_view text, std::size_t at, std::size_t& length) {
    static const std::array<std::pair<std::string_view, Variable>, 4> names = {{
        {"MATERIAL", Variable::Material}, {"INPUT", Variable::Input}, {"UDIM", Variable::Udim}, {"EXT", Variable::Ext}}};
    if (at < text.size() && text[at] == '$') {
        length = 1;
        return Variable::Dollar;
    }
    for (const auto& [name, variable] : names)
        if (text.substr(at, name.size()) == name) {
            length = name.size();
            return variable;
        }
    length = 0;
    return Variable::Unknown;
}

}  // namespace

std::string defaultNameTemplate(bool tiled) { return tiled ? "$MATERIAL_$INPUT.$UDIM.$EXT" : "$MATERIAL_$INPUT.$EXT"; }

std::optional<std::string> checkNameTemplate(std::string_view nameTemplate, bool tiled) {
    if (nameTemplate.empty()) return "the name template is empty";
    bool hasUdim = false;
    for (std::size_t i = 0; i < nameTemplate.size(); ++i) {
        if (nameTemplate[i] == '/' || nameTemplate[i] == '\\')
            return "the name template '" + std::string(nameTemplate) + "' names a folder; -o gives the folder";
        if (nameTemplate[i] != '$') continue;
        std::size_t length = 0;
        Variable v = variableAt(nameTemplate, i + 1, length);
        if (v == Variable::Unknown)
            return "unknown variable at '" + std::string(nameTemplate.substr(i)) +
                   "' in the name template (known: $MATERIAL, $INPUT, $UDIM, $EXT, $$)";
        hasUdim = hasUdim || v == Variable::Udim;
        i += length;
    }
    if (tiled && !hasUdim)
        return "the name template '" + std::string(nameTemplate) + "' has no $UDIM, but the bake covers UDIM tiles";
    return std::nullopt;
}

std::string expandNameTemplate(std::string_view nameTemplate, const NameFields& fields) {
    std::string out;
    for (std::size_t i = 0; i < nameTemplate.size(); ++i) {
        if (nameTemplate[i] != '$') {
            out += nameTemplate[i];
            continue;
        }
        std::size_t length = 0;
        switch (variableAt(nameTemplate, i + 1, length)) {
        case Variable::Material: out += fields.material; break;
        case Variable::Input: out += fields.input; break;
        case Variable::Udim: out += fields.udim; break;
        case Variable::Ext: out += fields.ext; break;
        case Variable::Dollar: out += '$'; break;
        case Variable::Unknown: out += '$'; break;
        }
        i += length;
    }
    return out;
}

}  // namespace mxkit::bake
