#include "mxkit/model/element.h"

#include <algorithm>

namespace mxkit {

Attribute& Element::setAttribute(std::string_view attributeName, std::string_view value) {
    if (Attribute* a = findAttribute(attributeName)) {
        a->value = std::string(value);
        return *a;
    }
    attributes.push_back(Attribute{std::string(attributeName), std::string(value), {}});
    return attributes.back();
}

bool Element::removeAttribute(std::string_view attributeName) {
    auto it = std::find_if(attributes.begin(), attributes.end(),
                           [&](const Attribute& a) { return a.name == attributeName; });
    if (it == attributes.end()) return false;
    attributes.erase(it);
    return true;
}

const Element* Element::findChild(std::string_view childName) const {
    for (const Element& c : children)
        if (c.isElement() && c.name() == childName) return &c;
    return nullptr;
}

Element* Element::findChild(std::string_view childName) {
    for (Element& c : children)
        if (c.isElement() && c.name() == childName) return &c;
    return nullptr;
}

std::vector<const Element*> Element::childElements(std::string_view ofCategory) const {
    std::vector<const Element*> out;
    for (const Element& c : children)
        if (c.isElement() && (ofCategory.empty() || c.category == ofCategory)) out.push_back(&c);
    return out;
}

Element& Element::addChild(Element child) {
    children.push_back(std::move(child));
    return children.back();
}

bool Element::sameContent(const Element& other) const {
    if (kind != other.kind || category != other.category || text != other.text) return false;
    if (attributes.size() != other.attributes.size() || children.size() != other.children.size()) return false;
    for (size_t i = 0; i < attributes.size(); ++i)
        if (attributes[i].name != other.attributes[i].name || attributes[i].value != other.attributes[i].value)
            return false;
    // Depth is bounded by the reader's element-depth limit, so this recursion cannot run away.
    for (size_t i = 0; i < children.size(); ++i)
        if (!children[i].sameContent(other.children[i])) return false;
    return true;
}

Element makeElement(std::string category, std::string name) {
    Element e;
    e.category = std::move(category);
    if (!name.empty()) e.setAttribute("name", name);
    return e;
}

Element makeComment(std::string text) {
    Element e;
    e.kind = NodeKind::Comment;
    e.text = std::move(text);
    return e;
}

}  // namespace mxkit
