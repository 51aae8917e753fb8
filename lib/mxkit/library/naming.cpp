#include "mxkit/library/naming.h"

#include <algorithm>
#include <cctype>

namespace mxkit {

std::string_view definitionPrefix(DefinitionKind kind) {
    switch (kind) {
        case DefinitionKind::NodeDef: return "ND_";
        case DefinitionKind::Implementation: return "IM_";
        case DefinitionKind::NodeGraph: return "NG_";
    }
    return "";
}

namespace {

std::vector<std::string> splitTokens(std::string_view text) {
    std::vector<std::string> tokens;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('_', start);
        if (end == std::string_view::npos) end = text.size();
        tokens.emplace_back(text.substr(start, end - start));
        start = end + 1;
    }
    return tokens;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

// A token that is `type`, possibly followed by qualifier capitals and digits ("color3FA", "floatI").
bool isTypeToken(std::string_view token, std::string_view type) {
    if (token.size() < type.size() || !equalsIgnoringCase(token.substr(0, type.size()), type)) return false;
    for (char c : token.substr(type.size()))
        if (!std::isupper(static_cast<unsigned char>(c)) && !std::isdigit(static_cast<unsigned char>(c))) return false;
    return true;
}

bool isAnyOf(std::string_view token, const std::vector<std::string>& types) {
    for (const std::string& t : types)
        if (isTypeToken(token, t)) return true;
    return false;
}

// The ways the version may be written, as trailing tokens: "1.0.0" -> {"100"}, {"1","0","0"}, {"1","0"}.
std::vector<std::vector<std::string>> versionSpellings(const std::string& version) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (start <= version.size()) {
        std::size_t end = version.find('.', start);
        if (end == std::string::npos) end = version.size();
        parts.push_back(version.substr(start, end - start));
        start = end + 1;
    }
    std::vector<std::vector<std::string>> spellings;
    std::string compact;
    for (const std::string& p : parts) compact += p;
    spellings.push_back({compact});
    for (std::size_t n = parts.size(); n >= 2; --n) spellings.emplace_back(parts.begin(), parts.begin() + static_cast<std::ptrdiff_t>(n));
    return spellings;
}

bool endsWith(const std::vector<std::string>& tokens, const std::vector<std::string>& tail) {
    return tokens.size() >= tail.size() && std::equal(tail.begin(), tail.end(), tokens.end() - static_cast<std::ptrdiff_t>(tail.size()));
}

bool typePartFollows(const std::vector<std::string>& part, const DefinitionSignature& s) {
    const std::vector<std::string>& outs = s.outputTypes;
    bool oneOutputType = !outs.empty() && std::all_of(outs.begin(), outs.end(), [&](const std::string& t) { return t == outs.front(); });
    switch (part.size()) {
        case 0: return s.onlyDefinition || outs.empty();
        case 1:
            // The output type, or an input type alone (established for nodes whose output type is implied).
            return (oneOutputType && isTypeToken(part[0], outs.front())) || isAnyOf(part[0], s.inputTypes);
        case 2:
            return isAnyOf(part[0], s.inputTypes) &&
                   ((oneOutputType && isTypeToken(part[1], outs.front())) || (outs.size() > 1 && isAnyOf(part[1], outs)));
        default: return false;
    }
}

}  // namespace

bool followsNamingConvention(DefinitionKind kind, std::string_view name, const DefinitionSignature& signature) {
    std::string stem = std::string(definitionPrefix(kind)) + signature.node;
    if (name.size() < stem.size() || name.compare(0, stem.size(), stem) != 0) return false;
    std::string_view rest = name.substr(stem.size());
    if (!rest.empty() && rest[0] != '_') return false;  // "ND_adder" is not node "add"
    std::vector<std::string> tokens = rest.empty() ? std::vector<std::string>{} : splitTokens(rest.substr(1));
    for (const std::string& t : tokens)
        if (t.empty()) return false;  // doubled or trailing underscores

    // Peel the optional version, then the optional target, off the end; what is left is the type part.
    std::vector<std::vector<std::string>> versions = {{}};
    if (!signature.version.empty())
        for (auto& v : versionSpellings(signature.version)) versions.push_back(v);
    for (const auto& version : versions) {
        if (!endsWith(tokens, version)) continue;
        std::vector<std::string> withoutVersion(tokens.begin(), tokens.end() - static_cast<std::ptrdiff_t>(version.size()));
        for (bool withTarget : {false, true}) {
            std::vector<std::string> part = withoutVersion;
            if (withTarget) {
                if (signature.target.empty() || part.empty() || part.back() != signature.target) continue;
                part.pop_back();
            }
            if (typePartFollows(part, signature)) return true;
        }
    }
    return false;
}

std::string conventionalName(DefinitionKind kind, const DefinitionSignature& signature) {
    std::string name = std::string(definitionPrefix(kind)) + signature.node;
    const std::vector<std::string>& outs = signature.outputTypes;
    bool oneOutputType = !outs.empty() && std::all_of(outs.begin(), outs.end(), [&](const std::string& t) { return t == outs.front(); });
    if (oneOutputType) name += "_" + outs.front();
    else if (!signature.inputTypes.empty()) name += "_" + signature.inputTypes.front();
    if (!signature.target.empty()) name += "_" + signature.target;
    if (!signature.version.empty()) {
        name += "_";
        for (char c : signature.version)
            if (c != '.') name += c;
    }
    return name;
}

}  // namespace mxkit
