#include "mxkit/io/writer.h"

#include "mxkit/io/pending_files.h"

namespace mxkit {
namespace {

void appendEscaped(std::string& out, std::string_view text, bool attribute) {
    for (char c : text) {
        switch (c) {
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '&': out += "&amp;"; break;
            case '"':
                if (attribute) out += "&quot;";
                else out += c;
                break;
            // Attribute-value normalisation would turn these into spaces on reading; keep them as written.
            case '\n': out += attribute ? "&#10;" : "\n"; break;
            case '\r': out += attribute ? "&#13;" : "&#13;"; break;
            case '\t': out += attribute ? "&#9;" : "\t"; break;
            default: out += c;
        }
    }
}

// A comment cannot hold "--" or end in "-"; such text (only possible in a model built in memory) is spaced.
void appendComment(std::string& out, std::string_view text) {
    std::string safe;
    for (char c : text) {
        if (c == '-' && !safe.empty() && safe.back() == '-') safe += ' ';
        safe += c;
    }
    if (!safe.empty() && safe.back() == '-') safe += ' ';
    out += "<!--";
    out += safe;
    out += "-->";
}

bool hasText(const Element& e) {
    for (const Element& c : e.children)
        if (c.kind == NodeKind::Text) return true;
    return false;
}

void writeElement(std::string& out, const Element& root, int indent) {
    // Iterative, like the reader: a frame is an element whose children are being written. An element with
    // text among its children is written compactly (no indentation inside), so the text reads back as it was.
    struct Frame {
        const Element* element;
        std::size_t next;
        int depth;
        bool compact;
    };
    auto pad = [&](int depth, bool compact) {
        if (!compact) out.append(static_cast<std::size_t>(depth * indent), ' ');
    };
    auto endLine = [&](bool compact) {
        if (!compact) out += '\n';
    };
    std::vector<Frame> stack;
    auto open = [&](const Element& e, int depth, bool compact) {
        pad(depth, compact);
        if (e.kind == NodeKind::Comment) {
            appendComment(out, e.text);
        } else if (e.kind == NodeKind::Text) {
            appendEscaped(out, e.text, false);
        } else {
            out += '<';
            out += e.category;
            for (const Attribute& a : e.attributes) {
                out += ' ';
                out += a.name;
                out += "=\"";
                appendEscaped(out, a.value, true);
                out += '"';
            }
            if (e.children.empty()) {
                out += " />";
            } else {
                out += '>';
                bool inner = compact || hasText(e);
                endLine(inner);
                stack.push_back({&e, 0, depth, inner});
                return;
            }
        }
        endLine(compact);
    };

    open(root, 0, false);
    while (!stack.empty()) {
        Frame& f = stack.back();
        if (f.next == f.element->children.size()) {
            bool outerCompact = stack.size() > 1 && stack[stack.size() - 2].compact;
            pad(f.depth, f.compact);
            out += "</";
            out += f.element->category;
            out += '>';
            stack.pop_back();
            endLine(outerCompact);
            continue;
        }
        const Element& child = f.element->children[f.next++];
        open(child, f.depth + 1, f.compact);  // may push, invalidating f
    }
}

}  // namespace

// The first element (depth first) with no category, or null.
const Element* uncategorised(const Element& root) {
    std::vector<const Element*> stack{&root};
    while (!stack.empty()) {
        const Element* e = stack.back();
        stack.pop_back();
        if (e->kind == NodeKind::Element && e->category.empty()) return e;
        for (const Element& c : e->children) stack.push_back(&c);
    }
    return nullptr;
}

DocumentText writeDocumentToString(const Document& document, const WriteOptions& options) {
    DocumentText result;
    if (const Element* bad = uncategorised(document.root)) {
        std::string name(bad->name());
        result.error = Diagnostic{Severity::Error, "io/write",
                                  "cannot write the document: element" + (name.empty() ? "" : " '" + name + "'") +
                                      " has no category, which XML cannot hold",
                                  bad->location, {}};
        return result;
    }
    result.text = "<?xml version=\"1.0\"?>\n";
    writeElement(result.text, document.root, options.indent);
    return result;
}

std::optional<Diagnostic> writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
    PendingFiles pending;
    if (std::optional<Diagnostic> failed = pending.writeText(path, contents)) return failed;
    return pending.commit();
}

std::optional<Diagnostic> writeDocumentToFile(const Document& document, const std::filesystem::path& path,
                                              const WriteOptions& options) {
    DocumentText text = writeDocumentToString(document, options);
    if (text.error) return text.error;
    return writeFileAtomically(path, text.text);
}

}  // namespace mxkit
