#include "table.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "mxkit/library/target_types.h"

namespace libgen {
namespace {

using mxkit::Element;

struct Line {
    int number = 0;
    std::string text;
};

// Logical lines: '#' starts a comment (outside quotes); a line that begins with whitespace continues the one
// before it.
std::vector<Line> logicalLines(std::istream& in) {
    std::vector<Line> lines;
    std::string raw;
    int number = 0;
    while (std::getline(in, raw)) {
        ++number;
        bool quoted = false;
        std::string text;
        for (char c : raw) {
            if (c == '"') quoted = !quoted;
            if (c == '#' && !quoted) break;
            text += c;
        }
        while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
        if (text.find_first_not_of(" \t") == std::string::npos) continue;
        bool continuation = std::isspace(static_cast<unsigned char>(text.front()));
        if (continuation && !lines.empty()) {
            lines.back().text += ' ' + text.substr(text.find_first_not_of(" \t"));
        } else {
            lines.push_back({number, text.substr(text.find_first_not_of(" \t"))});
        }
    }
    return lines;
}

// Splits on `separator` outside double quotes; quotes are kept (see unquote).
std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::string current;
    bool quoted = false;
    for (char c : text) {
        if (c == '"') quoted = !quoted;
        bool isSeparator = separator == ' ' ? (!quoted && std::isspace(static_cast<unsigned char>(c)))
                                            : (!quoted && c == separator);
        if (isSeparator) {
            if (separator != ' ' || !current.empty()) parts.push_back(current);
            current.clear();
        } else {
            current += c;
        }
    }
    if (separator != ' ' || !current.empty()) parts.push_back(current);
    return parts;
}

std::string unquote(const std::string& text) {
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"') return text.substr(1, text.size() - 2);
    return text;
}

// "key=value" (value unquoted); a bare key gives {key, ""} with hasValue false.
struct KeyValue {
    std::string key, value;
    bool hasValue = false;
};
KeyValue keyValue(const std::string& text) {
    std::size_t eq = std::string::npos;
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '"') quoted = !quoted;
        if (text[i] == '=' && !quoted) {
            eq = i;
            break;
        }
    }
    if (eq == std::string::npos) return {text, "", false};
    return {text.substr(0, eq), unquote(text.substr(eq + 1)), true};
}

int componentCount(const std::string& type) {
    if (type == "vector2") return 2;
    if (type == "color3" || type == "vector3") return 3;
    if (type == "color4" || type == "vector4") return 4;
    return 0;
}
int matrixSize(const std::string& type) {
    if (type == "matrix33") return 3;
    if (type == "matrix44") return 4;
    return 0;
}

// The value a table gives for a port of this type: a single number stands for all components of a vector or
// color, and for the diagonal of a matrix (0.0 elsewhere); a comma list is written with ", " between items.
std::string expandValue(const std::string& type, const std::string& text) {
    int n = componentCount(type), m = matrixSize(type);
    if ((n == 0 && m == 0) || text.empty()) return text;
    std::vector<std::string> items;
    for (std::string item : split(text, ',')) {
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        items.push_back(item);
    }
    if (items.size() == 1) {
        // Only a number is spread; anything else (a geomprop name such as Nworld) stands as written.
        char* end = nullptr;
        std::strtod(items[0].c_str(), &end);
        if (items[0].empty() || *end != '\0') return text;
        std::string scalar = items[0];
        items.clear();
        if (n) items.assign(static_cast<std::size_t>(n), scalar);
        for (int i = 0; i < m * m; ++i) items.push_back(i / m == i % m ? scalar : "0.0");
    }
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
    return out;
}

bool isTypeVariable(const std::string& type) { return type.size() == 1 && type[0] >= 'A' && type[0] <= 'Z'; }

struct PortSpec {
    std::string category;  // input, output, token
    std::string name, type;
    std::string value;
    bool hasValue = false;
    std::vector<KeyValue> attributes;
};

class Expander {
public:
    Expander(std::string file, Generated& out) : file_(std::move(file)), out_(out) {}

    void run(const std::vector<Line>& lines) {
        for (const Line& line : lines) {
            line_ = line.number;
            std::vector<std::string> tokens = split(line.text, ' ');
            if (tokens[0][0] == '@') directive(tokens);
            else family(tokens);
        }
    }
    std::vector<std::string> errors;

private:
    void error(const std::string& message) { errors.push_back(file_ + ":" + std::to_string(line_) + ": " + message); }

    Element* document() {
        if (current_ < 0) {
            error("no @file before the first element");
            return nullptr;
        }
        return &out_.files[static_cast<std::size_t>(current_)].second.root;
    }

    Element attributedElement(const std::string& category, const std::vector<std::string>& tokens, std::size_t from) {
        Element e = mxkit::makeElement(category);
        for (std::size_t i = from; i < tokens.size(); ++i) {
            KeyValue kv = keyValue(tokens[i]);
            if (!kv.hasValue) error("expected attribute=value, found '" + tokens[i] + "'");
            e.setAttribute(kv.key, kv.value);
        }
        return e;
    }

    void directive(const std::vector<std::string>& tokens) {
        const std::string& d = tokens[0];
        auto need = [&](std::size_t n) {
            if (tokens.size() < n) error(d + " needs " + std::to_string(n - 1) + " argument(s)");
            return tokens.size() >= n;
        };
        if (d == "@file") {
            if (!need(2)) return;
            mxkit::Document doc;
            doc.root = mxkit::makeElement("materialx");
            doc.root.setAttribute("version", "1.39");
            out_.files.emplace_back(tokens[1], std::move(doc));
            current_ = static_cast<int>(out_.files.size()) - 1;
            fileName_ = tokens[1];
            group_.clear();
        } else if (d == "@include") {
            if (!need(2)) return;
            if (Element* root = document()) {
                if (!root->hasAttribute("xmlns:xi")) root->setAttribute("xmlns:xi", "http://www.w3.org/2001/XInclude");
                Element include = mxkit::makeElement("xi:include");
                include.setAttribute("href", tokens[1]);
                root->addChild(std::move(include));
            }
        } else if (d == "@group") {
            if (need(2)) group_ = tokens[1];
        } else if (d == "@element") {
            if (!need(2)) return;
            if (tokens[1] == "typedef")
                for (std::size_t i = 2; i < tokens.size(); ++i)
                    if (keyValue(tokens[i]).key == "name") types_.insert(keyValue(tokens[i]).value);
            if (Element* root = document()) root->addChild(attributedElement(tokens[1], tokens, 2));
        } else if (d == "@child") {
            if (!need(2)) return;
            Element* root = document();
            if (!root) return;
            if (root->children.empty()) {
                error("@child without an @element before it");
                return;
            }
            root->children.back().addChild(attributedElement(tokens[1], tokens, 2));
        } else if (d == "@implementations") {
            implementations(tokens);
        } else {
            error("unknown directive " + d);
        }
    }

    // @implementations of=<file> target=<target> [except=node,node,...]: one implementation for every
    // nodedef of that generated file with no output of a type the target's generated <targetdef> leaves
    // unimplemented (mxkit/library/target_types.h), named IM_<rest of ND name>_<target>, with
    // function="mx_<node>".
    void implementations(const std::vector<std::string>& tokens) {
        std::string of, target;
        std::set<std::string> except;
        for (std::size_t i = 1; i < tokens.size(); ++i) {
            KeyValue kv = keyValue(tokens[i]);
            if (kv.key == "of") of = kv.value;
            else if (kv.key == "target") target = kv.value;
            else if (kv.key == "except")
                for (const std::string& node : split(kv.value, ',')) except.insert(node);
            else error("unknown @implementations argument " + kv.key);
        }
        auto found = out_.nodedefsByFile.find(of);
        if (found == out_.nodedefsByFile.end() || target.empty()) {
            error("@implementations needs of=<a file generated earlier> and target=<name>");
            return;
        }
        Element* root = document();
        if (!root) return;
        auto targetDef = [&](std::string_view name) -> const Element* {
            for (const auto& file : out_.files)
                for (const Element* e : file.second.root.childElements("targetdef"))
                    if (e->name() == name) return e;
            return nullptr;
        };
        if (!targetDef(target)) {
            error("@implementations target=" + target + ": no <targetdef> of that name generated earlier");
            return;
        }
        std::vector<std::string> unimplemented = mxkit::unimplementedTypes(targetDef, target);
        for (const Element& nd : found->second) {
            if (except.count(std::string(nd.attribute("node")))) continue;
            if (!mxkit::implementable(nd, unimplemented)) continue;
            std::string name(nd.name());
            if (name.rfind("ND_", 0) != 0) {
                error("nodedef " + name + " does not start with ND_; cannot derive its implementation's name");
                continue;
            }
            Element im = mxkit::makeElement("implementation", "IM_" + name.substr(3) + "_" + target);
            im.setAttribute("nodedef", name);
            im.setAttribute("target", target);
            // One kernel serves every type variant of a node: it reads its ports' sizes.
            im.setAttribute("function", "mx_" + std::string(nd.attribute("node")));
            root->addChild(std::move(im));
        }
    }

    bool parsePort(const std::string& token, const std::string& category, PortSpec& port) {
        std::vector<std::string> parts = split(token, ';');
        std::string head = parts[0];
        port.category = category;
        if (!head.empty() && head[0] == '*') {
            port.category = "token";
            head.erase(0, 1);
        }
        KeyValue nameType = keyValue(head);
        std::size_t colon = nameType.key.find(':');
        if (colon == std::string::npos) {
            error("port '" + token + "' needs name:type");
            return false;
        }
        port.name = nameType.key.substr(0, colon);
        port.type = nameType.key.substr(colon + 1);
        port.value = nameType.value;
        port.hasValue = nameType.hasValue;
        for (std::size_t i = 1; i < parts.size(); ++i) {
            KeyValue kv = keyValue(parts[i]);
            if (!kv.hasValue) {
                if (kv.key != "uniform") {
                    error("port attribute '" + kv.key + "' needs a value");
                    return false;
                }
                kv.value = "true";
                kv.hasValue = true;
            }
            port.attributes.push_back(kv);
        }
        return true;
    }

    // <node> [+attr=value ...] <input ...> -> <output ...> | <variant ...>
    void family(const std::vector<std::string>& tokens) {
        const std::string& node = tokens[0];
        std::vector<KeyValue> nodedefAttributes;
        std::vector<PortSpec> ports;
        std::vector<std::string> variants;
        int section = 0;  // 0 inputs, 1 outputs, 2 variants
        for (std::size_t i = 1; i < tokens.size(); ++i) {
            const std::string& t = tokens[i];
            if (t == "->" && section == 0) section = 1;
            else if (t == "|" && section < 2) section = 2;
            else if (section == 2) variants.push_back(t);
            else if (t[0] == '+') nodedefAttributes.push_back(keyValue(t.substr(1)));
            else {
                PortSpec port;
                if (!parsePort(t, section == 0 ? "input" : "output", port)) return;
                ports.push_back(port);
            }
        }
        if (section != 2 || variants.empty()) {
            error("node " + node + " needs '->' outputs and '|' followed by at least one variant");
            return;
        }
        std::vector<std::string> variables;
        for (const PortSpec& p : ports)
            if (isTypeVariable(p.type) && std::find(variables.begin(), variables.end(), p.type) == variables.end())
                variables.push_back(p.type);
        for (const std::string& variant : variants) {
            KeyValue kv = keyValue(variant);
            std::string suffix = kv.key;
            std::vector<std::string> binding;
            if (kv.hasValue) {
                binding = split(kv.value, '/');
            } else if (!variables.empty()) {
                std::vector<std::string> parts = split(suffix, '_');
                bool types = parts.size() <= variables.size();
                for (const std::string& p : parts) types = types && types_.count(p);
                if (!types) {
                    error("variant " + suffix + " of " + node + " does not name its types; write " + suffix + "=<type>/...");
                    continue;
                }
                binding = parts;
                while (binding.size() < variables.size()) binding.push_back(parts.back());
            }
            if (binding.size() != variables.size()) {
                error("variant " + variant + " of " + node + " binds " + std::to_string(binding.size()) + " type(s), the family has " +
                      std::to_string(variables.size()));
                continue;
            }
            auto resolve = [&](const std::string& type) {
                auto at = std::find(variables.begin(), variables.end(), type);
                return at == variables.end() ? type : binding[static_cast<std::size_t>(at - variables.begin())];
            };
            std::string name = suffix.rfind("ND_", 0) == 0 ? suffix : "ND_" + node + "_" + suffix;
            Element nd = mxkit::makeElement("nodedef", name);
            nd.setAttribute("node", node);
            bool hasGroup = false;
            for (const KeyValue& a : nodedefAttributes) hasGroup = hasGroup || a.key == "nodegroup";
            if (!group_.empty() && !hasGroup) nd.setAttribute("nodegroup", group_);
            for (const KeyValue& a : nodedefAttributes) nd.setAttribute(a.key, a.value);
            for (const PortSpec& p : ports) {
                std::string type = resolve(p.type);
                Element port = mxkit::makeElement(p.category, p.name);
                port.setAttribute("type", type);
                if (p.hasValue) port.setAttribute("value", expandValue(type, p.value));
                for (const KeyValue& a : p.attributes)
                    port.setAttribute(a.key, a.key == "default" ? expandValue(type, a.value) : a.value);
                nd.addChild(std::move(port));
            }
            if (!names_.insert(name).second) error("nodedef " + name + " is generated twice");
            out_.nodedefsByFile[fileName_].push_back(nd);
            if (Element* root = document()) root->addChild(std::move(nd));
        }
    }

    std::string file_;
    Generated& out_;
    int line_ = 0;
    int current_ = -1;
    std::string fileName_;
    std::string group_;
    std::set<std::string> names_;
    std::set<std::string> types_ = {"boolean", "integer", "float", "color3", "color4", "vector2", "vector3",
                                    "vector4", "matrix33", "matrix44", "string", "filename", "geomname"};
};

}  // namespace

std::vector<std::string> expandTable(const std::filesystem::path& table, Generated& out) {
    std::ifstream in(table);
    if (!in) return {table.string() + ": cannot open"};
    Expander expander(table.string(), out);
    expander.run(logicalLines(in));
    return expander.errors;
}

}  // namespace libgen
