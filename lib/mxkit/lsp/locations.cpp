#include "mxkit/lsp/locations.h"

#include <cctype>

#include "mxkit/lint/report.h"

namespace fs = std::filesystem;

namespace mxkit::lsp {
namespace {

bool isNameChar(char c) {
    unsigned char b = static_cast<unsigned char>(c);
    return std::isalnum(b) || b >= 0x80 || c == '_' || c == ':' || c == '-' || c == '.';
}
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

}  // namespace

std::string uriOf(const fs::path& path) {
    std::error_code ec;
    return lint::fileUri(fs::absolute(path, ec).lexically_normal());
}

std::optional<fs::path> pathOfUri(std::string_view uri) {
    constexpr std::string_view scheme = "file://";
    if (uri.size() < scheme.size() || uri.substr(0, scheme.size()) != scheme) return std::nullopt;
    uri.remove_prefix(scheme.size());
    // file://host/path: only the local host (empty or "localhost") names a path here.
    std::size_t slash = uri.find('/');
    if (slash == std::string_view::npos) return std::nullopt;
    std::string_view host = uri.substr(0, slash);
    if (!host.empty() && host != "localhost") return std::nullopt;
    uri.remove_prefix(slash);
    std::string path;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && hexValue(uri[i + 1]) >= 0 && hexValue(uri[i + 2]) >= 0) {
            path += static_cast<char>(hexValue(uri[i + 1]) * 16 + hexValue(uri[i + 2]));
            i += 2;
        } else if (uri[i] == '?' || uri[i] == '#') {
            break;
        } else {
            path += uri[i];
        }
    }
    if (path.find('\0') != std::string::npos) return std::nullopt;
    return fs::path(path).lexically_normal();
}

std::optional<Span> attributeValueAt(std::string_view text, std::size_t offset) {
    std::size_t at = offset;
    while (at < text.size() && isNameChar(text[at])) ++at;
    if (at == offset) return std::nullopt;
    while (at < text.size() && isSpace(text[at])) ++at;
    if (at >= text.size() || text[at] != '=') return std::nullopt;
    ++at;
    while (at < text.size() && isSpace(text[at])) ++at;
    if (at >= text.size() || (text[at] != '"' && text[at] != '\'')) return std::nullopt;
    std::size_t close = text.find(text[at], at + 1);
    if (close == std::string_view::npos) return std::nullopt;
    return Span{at + 1, close};
}

Span spanAt(std::string_view text, std::size_t offset) {
    if (offset >= text.size()) return {text.size(), text.size()};
    if (text.compare(offset, 4, "<!--") == 0) {
        std::size_t end = text.find("-->", offset + 4);
        return {offset, end == std::string_view::npos ? text.size() : end + 3};
    }
    if (text[offset] == '<') {
        std::size_t end = offset + 1;
        while (end < text.size() && isNameChar(text[end])) ++end;
        return {offset, end};
    }
    if (isNameChar(text[offset])) {
        if (std::optional<Span> value = attributeValueAt(text, offset)) return {offset, value->to + 1};
        std::size_t end = offset;
        while (end < text.size() && isNameChar(text[end])) ++end;
        return {offset, end};
    }
    std::size_t end = offset + 1;
    while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) ++end;
    return {offset, end};
}

Range rangeOf(const TextLines& lines, const SourceLocation& location) {
    if (!location.known()) return {};
    if (location.column == 0) {
        std::uint32_t line = location.line - 1;
        return {{line, 0}, lines.positionOf(lines.lineEnd(line))};
    }
    Span span = spanAt(lines.text(), lines.offsetOfLocation(location.line, location.column));
    return {lines.positionOf(span.from), lines.positionOf(span.to)};
}

nlohmann::json toJson(const Position& position) { return {{"line", position.line}, {"character", position.character}}; }

nlohmann::json toJson(const Range& range) { return {{"start", toJson(range.start)}, {"end", toJson(range.end)}}; }

std::optional<nlohmann::json> locationJson(const SourceLocation& location, const TextSource& texts) {
    if (!location.file || location.path().empty()) return std::nullopt;
    Range range;
    if (std::optional<std::string> text = texts(location.path())) range = rangeOf(TextLines(*text), location);
    return nlohmann::json{{"uri", uriOf(location.path())}, {"range", toJson(range)}};
}

}  // namespace mxkit::lsp
