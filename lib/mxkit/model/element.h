#pragma once
// The plain document model: a tree of elements with their attributes in document order, comments and text
// kept where they stood, and a SourceLocation on everything. Values stay the strings the file holds; typed
// values are parsed on demand (see value.h), so writing a model back reproduces the file's content exactly.

#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/source_location.h"

namespace mxkit {

struct Attribute {
    std::string name;
    std::string value;
    SourceLocation location;  // of the attribute's name
};

enum class NodeKind { Element, Comment, Text };

struct Element {
    NodeKind kind = NodeKind::Element;
    std::string category;  // the XML tag: "nodedef", "input", "xi:include"; empty for comments and text
    std::string text;      // the content of a comment or text node
    std::vector<Attribute> attributes;
    std::vector<Element> children;  // elements, comments and text, in document order
    SourceLocation location;        // of the opening "<" of the tag (or of the comment)

    bool isElement() const { return kind == NodeKind::Element; }
    bool isComment() const { return kind == NodeKind::Comment; }

    // Is this element of that category? (A string_view comparison, inline: comparing a std::string with a
    // literal calls out of line into libstdc++, and rules compare categories millions of times a run.)
    bool is(std::string_view ofCategory) const { return std::string_view(category) == ofCategory; }

    // Inline for the same reason: rules look attributes up about a million times in a corpus run.
    const Attribute* findAttribute(std::string_view attributeName) const {
        for (const Attribute& a : attributes)
            if (std::string_view(a.name) == attributeName) return &a;
        return nullptr;
    }
    Attribute* findAttribute(std::string_view attributeName) {
        for (Attribute& a : attributes)
            if (std::string_view(a.name) == attributeName) return &a;
        return nullptr;
    }
    bool hasAttribute(std::string_view attributeName) const { return findAttribute(attributeName) != nullptr; }
    // The attribute's value, or empty when the attribute is absent.
    std::string_view attribute(std::string_view attributeName) const {
        const Attribute* a = findAttribute(attributeName);
        return a ? std::string_view(a->value) : std::string_view();
    }
    // Sets the value, appending the attribute when it is new; returns it.
    Attribute& setAttribute(std::string_view attributeName, std::string_view value);
    bool removeAttribute(std::string_view attributeName);

    std::string_view name() const { return attribute("name"); }
    std::string_view type() const { return attribute("type"); }

    // The first child element with this name attribute (comments and text are never matched).
    const Element* findChild(std::string_view childName) const;
    Element* findChild(std::string_view childName);
    // Child elements only, of one category or of any when category is empty.
    std::vector<const Element*> childElements(std::string_view ofCategory = {}) const;
    Element& addChild(Element child);

    // Structural equality: kind, category, text, attributes (names, values, order) and children.
    // Locations are deliberately ignored, so that a written and re-read model compares equal.
    bool sameContent(const Element& other) const;
};

Element makeElement(std::string category, std::string name = {});
Element makeComment(std::string text);

}  // namespace mxkit
