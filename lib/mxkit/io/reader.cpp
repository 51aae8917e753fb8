#include "mxkit/io/reader.h"

#include "mxkit/archive/file_tree.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <pugixml.hpp>
#include <system_error>

namespace mxkit {

// ---------------------------------------------------------------------------------------------------------
// LineTable

namespace {
// Whether any byte of [p, p + n) is 0x80 or above, eight bytes at a time.
bool hasHighByte(const char* p, std::size_t n) {
    std::size_t i = 0;
    // 32 bytes a step while there are that many (the compiler keeps the four words in registers).
    for (; i + 32 <= n; i += 32) {
        std::uint64_t w[4];
        std::memcpy(w, p + i, 32);
        if ((w[0] | w[1] | w[2] | w[3]) & 0x8080808080808080ull) return true;
    }
    for (; i + 8 <= n; i += 8) {
        std::uint64_t word;
        std::memcpy(&word, p + i, 8);
        if (word & 0x8080808080808080ull) return true;
    }
    for (; i < n; ++i)
        if (static_cast<unsigned char>(p[i]) & 0x80) return true;
    return false;
}
}  // namespace

LineTable::LineTable(std::string_view text) : LineTable(text, !hasHighByte(text.data(), text.size())) {}

LineTable::LineTable(std::string_view text, bool ascii) : text_(text), ascii_(ascii) {
    lineStarts_.reserve(text.size() / 32 + 1);
    lineStarts_.push_back(0);
    const char* begin = text.data();
    const char* end = begin + text.size();
    for (const char* p = begin; p < end;) {
        const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
        if (!nl) break;
        p = static_cast<const char*>(nl) + 1;
        lineStarts_.push_back(static_cast<std::size_t>(p - begin));
    }
}

LineTable::Position LineTable::locate(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    std::size_t lineIndex = lastLineIndex_;
    if (offset >= lastOffset_) {
        // Usually the same line or one of the next few.
        for (int steps = 0; lineIndex + 1 < lineStarts_.size() && lineStarts_[lineIndex + 1] <= offset; ++steps) {
            if (steps == 8) {
                lineIndex = static_cast<std::size_t>(
                    std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset) - lineStarts_.begin()) - 1;
                break;
            }
            ++lineIndex;
        }
    } else {
        lineIndex = static_cast<std::size_t>(
            std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset) - lineStarts_.begin()) - 1;
    }
    std::size_t lineStart = lineStarts_[lineIndex];
    std::uint32_t line = static_cast<std::uint32_t>(lineIndex + 1);

    std::size_t from = lineStart;
    std::uint32_t column = 1;
    if (lastPosition_.line == line && lastOffset_ >= lineStart && lastOffset_ <= offset) {
        from = lastOffset_;
        column = lastPosition_.column;
    }
    if (ascii_) {
        column += static_cast<std::uint32_t>(offset - from);
    } else {
        for (std::size_t i = from; i < offset; ++i)
            if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;  // count code points
    }
    lastOffset_ = offset;
    lastLineIndex_ = lineIndex;
    lastPosition_ = {line, column};
    return lastPosition_;
}

namespace {

constexpr const char* kXIncludeNamespace = "http://www.w3.org/2001/XInclude";

// Offset of the first byte that does not belong to well-formed UTF-8, or npos.
std::size_t findInvalidUtf8(std::string_view text) {
    const auto* s = reinterpret_cast<const unsigned char*>(text.data());
    std::size_t n = text.size(), i = 0;
    while (i < n) {
        // Runs of ASCII, the bulk of any MaterialX file, are skipped eight bytes at a time.
        if (i + 8 <= n && !hasHighByte(text.data() + i, 8)) {
            i += 8;
            continue;
        }
        unsigned char c = s[i];
        if (c < 0x80) {
            ++i;
            continue;
        }
        std::size_t len;
        std::uint32_t cp;
        if ((c & 0xE0) == 0xC0) { len = 2; cp = c & 0x1F; }
        else if ((c & 0xF0) == 0xE0) { len = 3; cp = c & 0x0F; }
        else if ((c & 0xF8) == 0xF0) { len = 4; cp = c & 0x07; }
        else return i;
        if (i + len > n) return i;
        for (std::size_t k = 1; k < len; ++k) {
            if ((s[i + k] & 0xC0) != 0x80) return i;
            cp = (cp << 6) | (s[i + k] & 0x3F);
        }
        // Overlong forms, UTF-16 surrogates and values past U+10FFFF are not UTF-8.
        if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) ||
            (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF)
            return i;
        i += len;
    }
    return std::string_view::npos;
}

class Reader {
public:
    Reader(std::string_view text, const std::string& path, const ReadLimits& limits)
        : original_(text),
          file_(std::make_shared<const std::string>(path)),
          ascii_(!hasHighByte(text.data(), text.size())),
          lines_(text, ascii_),
          limits_(limits) {}

    ReadResult run();

private:
    SourceLocation at(std::size_t offset) const {
        LineTable::Position p = lines_.locate(offset);
        return SourceLocation{file_, p.line, p.column};
    }
    // Location of a string pugixml parsed in place, or unknown when it does not point into the buffer.
    SourceLocation atPointer(const char* p, std::ptrdiff_t adjust = 0) const {
        const char* begin = buffer_.data();
        if (!p || p < begin || p >= begin + buffer_.size()) return SourceLocation{file_, 0, 0};
        std::ptrdiff_t off = (p - begin) + adjust;
        return at(static_cast<std::size_t>(std::max<std::ptrdiff_t>(off, 0)));
    }
    void error(std::string code, std::string message, SourceLocation where) {
        result_.diagnostics.push_back(Diagnostic{Severity::Error, std::move(code), std::move(message), std::move(where), {}});
    }
    void note(Document& doc, std::string code, std::string message, SourceLocation where) {
        doc.leniencies.push_back(Diagnostic{Severity::Note, std::move(code), std::move(message), std::move(where), {}});
    }

    void convertAttributes(const pugi::xml_node& node, Element& element, Document& doc);
    bool convertTree(const pugi::xml_node& rootNode, Document& doc);

    std::string_view original_;
    std::shared_ptr<const std::string> file_;
    bool ascii_;  // no byte of 0x80 or above: then valid UTF-8, and a column is an offset in its line
    LineTable lines_;
    ReadLimits limits_;
    std::string buffer_;  // the copy pugixml parses in place
    std::vector<std::pair<const char*, const char*>> attributeScratch_;  // one element's names and values
    ReadResult result_;
    bool reportedRawLt_ = false;
};

void Reader::convertAttributes(const pugi::xml_node& node, Element& element, Document& doc) {
    // One walk over pugixml's attributes (each step is a call into the shared library), kept in a buffer
    // the reader reuses, so that the element's vector is sized once: growing it attribute by attribute was
    // a large part of loading the libraries.
    attributeScratch_.clear();
    for (pugi::xml_attribute a = node.first_attribute(); a; a = a.next_attribute())
        attributeScratch_.push_back({a.name(), a.value()});
    element.attributes.reserve(attributeScratch_.size());
    std::size_t children = 0;
    for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) ++children;
    element.children.reserve(children);
    const char* begin = buffer_.data();
    const char* end = begin + buffer_.size();
    for (const auto& [name, v] : attributeScratch_) {
        // Built in place (an attribute moved into the vector cost as much again as building it).
        Attribute& attr = element.attributes.emplace_back();
        std::size_t valueSize = std::strlen(v);
        // (Constructed and moved in: assigning into the empty strings goes through libstdc++'s general,
        // out-of-line replace.)
        attr.name = std::string(name, std::strlen(name));
        attr.value = std::string(v, valueSize);
        attr.location = atPointer(name);
        // Strict XML forbids a raw '<' in an attribute value; MaterialX files use it for <UDIM> tokens.
        // A raw '<' survives parsing as '<', so a value without one (nearly all) needs no look at the file.
        if (std::memchr(v, '<', valueSize) && v > begin && v < end) {
            std::size_t start = static_cast<std::size_t>(v - begin);
            char quote = original_[start - 1];
            if (quote == '"' || quote == '\'') {
                std::size_t close = original_.find(quote, start);
                std::size_t lt = original_.substr(0, close).find('<', start);
                if (lt != std::string_view::npos) {
                    note(doc, "xml/raw-lt-in-attribute",
                         "attribute '" + attr.name + "' holds a raw '<', which strict XML forbids (write &lt;)",
                         at(lt));
                }
            }
        }
    }
}

bool Reader::convertTree(const pugi::xml_node& rootNode, Document& doc) {
    struct Frame {
        pugi::xml_node next;
        Element* element;
    };
    std::vector<Frame> stack;
    std::size_t topLevel = 0;
    for (pugi::xml_node c = rootNode.first_child(); c; c = c.next_sibling()) ++topLevel;
    doc.root.children.reserve(doc.root.children.size() + topLevel);
    stack.push_back({rootNode.first_child(), &doc.root});
    while (!stack.empty()) {
        pugi::xml_node node = stack.back().next;
        if (!node) {
            stack.pop_back();
            continue;
        }
        stack.back().next = node.next_sibling();
        Element* parent = stack.back().element;
        switch (node.type()) {
            case pugi::node_element: {
                if (stack.size() >= limits_.maxElementDepth) {
                    error("xml/too-deep",
                          "elements nest deeper than " + std::to_string(limits_.maxElementDepth) +
                              " levels (mxkit's limit; MaterialX documents nest a few levels)",
                          atPointer(node.name(), -1));
                    return false;
                }
                // Built in place, as the attributes are. (The parent's children were reserved, so the
                // pointers the stack holds stay valid.)
                Element& e = parent->children.emplace_back();
                e.category = std::string(node.name());
                e.location = atPointer(node.name(), -1);
                convertAttributes(node, e, doc);
                stack.push_back({node.first_child(), &e});
                break;
            }
            case pugi::node_comment: {
                Element c = makeComment(node.value());
                c.location = atPointer(node.value(), -4);
                parent->children.push_back(std::move(c));
                break;
            }
            case pugi::node_pcdata:
            case pugi::node_cdata: {
                Element t;
                t.kind = NodeKind::Text;
                t.text = node.value();
                t.location = atPointer(node.value());
                parent->children.push_back(std::move(t));
                break;
            }
            default: break;  // declarations and processing instructions carry nothing of MaterialX
        }
    }
    return true;
}

ReadResult Reader::run() {
    if (original_.empty() || original_.find_first_not_of(" \t\r\n") == std::string_view::npos) {
        error("xml/empty", "the file is empty, not a MaterialX document", SourceLocation{file_, 0, 0});
        return std::move(result_);
    }
    std::string_view text = original_;
    if (text.size() >= 2 && (text.substr(0, 2) == "\xFF\xFE" || text.substr(0, 2) == "\xFE\xFF")) {
        error("xml/encoding", "the file is UTF-16; MaterialX documents are UTF-8", at(0));
        return std::move(result_);
    }
    if (std::size_t bad = ascii_ ? std::string_view::npos : findInvalidUtf8(text); bad != std::string_view::npos) {
        error("xml/encoding", "invalid UTF-8 (byte 0x" + [&] {
            static const char* hex = "0123456789ABCDEF";
            unsigned char c = static_cast<unsigned char>(text[bad]);
            return std::string{hex[c >> 4], hex[c & 15]};
        }() + "); MaterialX documents are UTF-8", at(bad));
        return std::move(result_);
    }
    if (text.find('\0') != std::string_view::npos) {
        error("xml/encoding", "the file holds a NUL byte; it is binary, not a MaterialX document",
              at(text.find('\0')));
        return std::move(result_);
    }

    buffer_.assign(text.data(), text.size());
    pugi::xml_document xml;
    // parse_default without parse_doctype: a DOCTYPE is skipped and its entities are never expanded.
    unsigned options = pugi::parse_default | pugi::parse_comments;
    pugi::xml_parse_result parsed = xml.load_buffer_inplace(buffer_.data(), buffer_.size(), options, pugi::encoding_utf8);
    if (!parsed) {
        std::size_t offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(parsed.offset, 0));
        std::string what = parsed.description();
        if (parsed.status == pugi::status_end_element_mismatch) {
            // pugixml points at the closing tag's name; say which tag it is.
            std::size_t end = std::min(text.find_first_of("> \t\r\n", offset), text.size());
            what = "closing tag </" + std::string(text.substr(offset, end - offset)) +
                   "> does not match the element it closes";
        } else if (parsed.offset >= static_cast<std::ptrdiff_t>(text.size())) {
            what += " (the file ends too early: is it truncated?)";
        }
        error("xml/syntax", "malformed XML: " + what, at(offset));
        return std::move(result_);
    }

    pugi::xml_node root;
    for (pugi::xml_node n = xml.first_child(); n; n = n.next_sibling()) {
        if (n.type() != pugi::node_element) continue;
        if (root) {
            error("xml/syntax", "malformed XML: more than one root element", atPointer(n.name(), -1));
            return std::move(result_);
        }
        root = n;
    }
    if (!root) {
        error("xml/no-root", "no root element; a MaterialX document has one <materialx> element", at(0));
        return std::move(result_);
    }
    if (std::strcmp(root.name(), "materialx") != 0) {
        error("xml/not-materialx", std::string("the root element is <") + root.name() +
                                       ">, not <materialx>: this is not a MaterialX document",
              atPointer(root.name(), -1));
        return std::move(result_);
    }

    Document doc;
    doc.file = file_;
    doc.root.category = "materialx";
    doc.root.location = atPointer(root.name(), -1);
    convertAttributes(root, doc.root, doc);
    // Only the prolog, before the root's tag, can hold a DOCTYPE (searching the whole text stopped at every '<').
    std::string_view prolog = text.substr(0, static_cast<std::size_t>(root.name() - buffer_.data()));
    if (std::size_t dt = prolog.find("<!DOCTYPE"); dt != std::string_view::npos) {
        result_.diagnostics.push_back(Diagnostic{Severity::Warning, "xml/doctype",
            "a DOCTYPE is ignored: MaterialX documents have none, and the entities it declares are not expanded",
            at(dt), {}});
    }

    // The XInclude prefix: whichever one the root binds to the XInclude namespace, else "xi" leniently.
    bool declared = false;
    for (const Attribute& a : doc.root.attributes) {
        if (a.name.rfind("xmlns:", 0) == 0 && a.value == kXIncludeNamespace) {
            doc.xincludePrefix = a.name.substr(6);
            declared = true;
        }
    }
    if (!convertTree(root, doc)) return std::move(result_);

    if (!declared) {
        // Find the first include element, if any, to point at; MaterialX accepts xi: undeclared.
        std::vector<const Element*> todo{&doc.root};
        while (!todo.empty()) {
            const Element* e = todo.back();
            todo.pop_back();
            if (e->is("xi:include") && !e->hasAttribute("xmlns:xi")) {
                note(doc, "xml/undeclared-xinclude-prefix",
                     "the xi: prefix is used without xmlns:xi=\"http://www.w3.org/2001/XInclude\" on the root",
                     e->location);
                break;
            }
            for (auto it = e->children.rbegin(); it != e->children.rend(); ++it)
                if (it->isElement()) todo.push_back(&*it);
        }
    }
    result_.document = std::move(doc);
    return std::move(result_);
}

}  // namespace

Diagnostic fileTooLarge(const std::string& path, std::uint64_t size, const ReadLimits& limits) {
    return Diagnostic{Severity::Error, "io/too-large",
                      "the file is " + std::to_string(size) + " bytes, over mxkit's limit of " + std::to_string(limits.maxFileBytes),
                      SourceLocation{std::make_shared<const std::string>(path), 0, 0}, {}};
}

ReadResult readDocumentFromString(std::string_view text, const std::string& path, const ReadLimits& limits) {
    if (text.size() > limits.maxFileBytes) {
        ReadResult r;
        r.diagnostics.push_back(fileTooLarge(path, text.size(), limits));
        return r;
    }
    return Reader(text, path, limits).run();
}

ReadResult readDocumentFromFile(const std::filesystem::path& path, const ReadLimits& limits) {
    ReadResult r;
    auto where = SourceLocation{std::make_shared<const std::string>(path.string()), 0, 0};
    // An archive's entry ("pkg.zip!/x.mtlx", archive/file_tree.h) is read from the archive, in memory.
    if (path.native().find('!') != std::string::npos && splitArchiveMemberPath(path)) {
        std::string why;
        std::optional<std::string> bytes = readArchiveMember(path, &why, limits.maxFileBytes);
        if (bytes) return readDocumentFromString(*bytes, path.string(), limits);
        r.diagnostics.push_back(Diagnostic{Severity::Error, "io/unreadable", "cannot read: " + why, where, {}});
        return r;
    }
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        r.diagnostics.push_back(Diagnostic{Severity::Error, "io/unreadable", "cannot read: it is a directory", where, {}});
        return r;
    }
    // open, fstat, read, close: a std::ifstream took three seeks and two reads more per file, and a corpus
    // lint reads a few hundred files.
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        int err = errno;
        r.diagnostics.push_back(Diagnostic{Severity::Error, "io/unreadable",
                                           std::string("cannot read: ") + std::strerror(err ? err : ENOENT), where, {}});
        return r;
    }
    struct FileCloser {
        int fd;
        ~FileCloser() { ::close(fd); }
    } closer{fd};
    struct stat st;
    std::uint64_t size = ::fstat(fd, &st) == 0 && st.st_size > 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
    if (size > limits.maxFileBytes) {
        r.diagnostics.push_back(fileTooLarge(path.string(), size, limits));
        return r;
    }
    std::string text(static_cast<std::size_t>(size), '\0');
    std::size_t got = 0;
    while (got < text.size()) {
        ssize_t n = ::read(fd, text.data() + got, text.size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        got += static_cast<std::size_t>(n);
    }
    if (got < text.size()) {
        r.diagnostics.push_back(Diagnostic{Severity::Error, "io/unreadable", "cannot read: read failed", where, {}});
        return r;
    }
    return readDocumentFromString(text, path.string(), limits);
}

}  // namespace mxkit
