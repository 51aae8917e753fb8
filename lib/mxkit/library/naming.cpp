#include "mxkit/library/naming.h"

namespace mxkit {

std::string_view definitionPrefix(DefinitionKind kind) {
    switch (kind) {
        case DefinitionKind::NodeDef: return "ND_";
        case DefinitionKind::Implementation: return "IM_";
        case DefinitionKind::NodeGraph: return "NG_";
    }
    return "";
}

std::set<std::string> conventionalNames(DefinitionKind kind, const DefinitionSignature& signature) {
    std::set<std::string> inputs(signature.inputTypes.begin(), signature.inputTypes.end());
    std::set<std::string> typeParts;
    const std::vector<std::string>& outputs = signature.outputTypes;
    bool oneOutputType = !outputs.empty();
    for (const std::string& t : outputs) oneOutputType = oneOutputType && t == outputs.front();
    if (outputs.size() > 1)
        for (const std::string& in : inputs) typeParts.insert(in);
    if (oneOutputType) {
        typeParts.insert(outputs.front());
        for (const std::string& in : inputs) typeParts.insert(in + "_" + outputs.front());
    }
    if (outputs.empty()) typeParts.insert("");

    std::vector<std::string> targets = {""};
    if (!signature.target.empty()) targets.push_back("_" + signature.target);
    std::vector<std::string> versions = {""};
    if (!signature.version.empty()) {
        std::string compact;
        for (char c : signature.version)
            if (c != '.') compact += c;
        versions.push_back("_" + compact);
    }
    std::set<std::string> names;
    std::string stem = std::string(definitionPrefix(kind)) + signature.node;
    for (const std::string& part : typeParts)
        for (const std::string& target : targets)
            for (const std::string& version : versions)
                names.insert(stem + (part.empty() ? "" : "_" + part) + target + version);
    return names;
}

bool followsNamingConvention(DefinitionKind kind, std::string_view name, const DefinitionSignature& signature) {
    return conventionalNames(kind, signature).count(std::string(name)) > 0;
}

}  // namespace mxkit
