#include "mxkit/lsp/positions.h"

#include <algorithm>

namespace mxkit::lsp {
namespace {

// A code point as the reader counts columns (io/reader.h, LineTable): a byte that is no UTF-8
// continuation byte and the continuation bytes after it, so that invalid text still advances one column a
// byte. Returns the offset after it, before `end`.
std::size_t nextCodePoint(std::string_view text, std::size_t at, std::size_t end) {
    ++at;
    while (at < end && (static_cast<unsigned char>(text[at]) & 0xC0) == 0x80) ++at;
    return at;
}
// Its length in UTF-16: two code units for a code point beyond the basic plane (a four-byte sequence).
std::uint32_t utf16Units(unsigned char lead) { return lead >= 0xF0 ? 2 : 1; }

}  // namespace

TextLines::TextLines(std::string_view text) : text_(text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') starts_.push_back(i + 1);
}

std::size_t TextLines::lineStart(std::uint32_t line) const {
    return line < starts_.size() ? starts_[line] : text_.size();
}

std::size_t TextLines::lineEnd(std::uint32_t line) const {
    if (line >= starts_.size()) return text_.size();
    std::size_t end = line + 1 < starts_.size() ? starts_[line + 1] - 1 : text_.size();
    if (end > starts_[line] && text_[end - 1] == '\r') --end;
    return end;
}

std::size_t TextLines::offsetOf(Position position) const {
    std::size_t at = lineStart(position.line), end = lineEnd(position.line);
    std::uint32_t units = 0;
    while (at < end && units < position.character) {
        units += utf16Units(static_cast<unsigned char>(text_[at]));
        at = nextCodePoint(text_, at, end);
    }
    return at;
}

Position TextLines::positionOf(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    auto after = std::upper_bound(starts_.begin(), starts_.end(), offset);
    std::uint32_t line = static_cast<std::uint32_t>(after - starts_.begin() - 1);
    std::uint32_t units = 0;
    for (std::size_t at = starts_[line]; at < offset; at = nextCodePoint(text_, at, offset))
        units += utf16Units(static_cast<unsigned char>(text_[at]));
    return {line, units};
}

std::size_t TextLines::offsetOfLocation(std::uint32_t line, std::uint32_t column) const {
    if (line == 0) return 0;
    std::size_t at = lineStart(line - 1), end = lineEnd(line - 1);
    for (std::uint32_t c = 1; c < column && at < end; ++c) at = nextCodePoint(text_, at, end);
    return at;
}

}  // namespace mxkit::lsp
