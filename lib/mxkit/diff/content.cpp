#include "mxkit/diff/content.h"

#include <algorithm>
#include <vector>

namespace mxkit::diff {

std::string normalizedValue(std::string_view text) {
    // MaterialX splits a value at any run of commas and spaces.
    std::string out;
    bool separator = false;
    for (char c : text) {
        if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            separator = true;
            continue;
        }
        if (separator && !out.empty()) out += ',';
        separator = false;
        out += c;
    }
    return out;
}

namespace {

// Attributes holding values, where spacing is not meaning; other attributes (doc, names) are kept as written.
bool holdsValue(std::string_view attribute) {
    for (std::string_view a : {"value", "enumvalues", "uimin", "uimax", "uisoftmin", "uisoftmax", "uistep"})
        if (attribute == a) return true;
    return false;
}

}  // namespace

std::string contentKey(const Element& element, std::initializer_list<std::string_view> ignore) {
    std::vector<std::string> attributes;
    for (const Attribute& a : element.attributes) {
        if (std::find(ignore.begin(), ignore.end(), std::string_view(a.name)) != ignore.end()) continue;
        attributes.push_back(a.name + "=\"" + (holdsValue(a.name) ? normalizedValue(a.value) : a.value) + "\"");
    }
    std::sort(attributes.begin(), attributes.end());
    std::vector<std::string> children;
    for (const Element& child : element.children)
        if (child.isElement()) children.push_back(contentKey(child));
    std::sort(children.begin(), children.end());
    std::string key = "<" + element.category;
    for (const std::string& a : attributes) key += " " + a;
    key += ">";
    for (const std::string& c : children) key += c;
    key += "</>";
    return key;
}

}  // namespace mxkit::diff
