#pragma once
// Positions in an editor's text: LSP counts lines from 0 and columns in UTF-16 code units (the protocol's
// default encoding, the one every client supports); mxkit's SourceLocation counts both from 1 and columns
// in code points (model/source_location.h). The two agree on ASCII lines only, so every position that
// crosses the protocol is converted here, against the text it is about.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mxkit::lsp {

struct Position {
    std::uint32_t line = 0;       // from 0
    std::uint32_t character = 0;  // UTF-16 code units from the line's start
    bool operator==(const Position& o) const { return line == o.line && character == o.character; }
};

struct Range {
    Position start, end;
};

class TextLines {
public:
    explicit TextLines(std::string_view text);
    std::string_view text() const { return text_; }
    std::size_t lineCount() const { return starts_.size(); }
    // The byte offset of a line's start and its end (before its newline); lines past the end clamp.
    std::size_t lineStart(std::uint32_t line) const;
    std::size_t lineEnd(std::uint32_t line) const;

    // A byte offset of an LSP position; a character past the line's end is its end (as the protocol asks).
    std::size_t offsetOf(Position position) const;
    Position positionOf(std::size_t offset) const;
    // The byte offset of a SourceLocation's line and column (1-based, code points); column 0 is the line's start.
    std::size_t offsetOfLocation(std::uint32_t line, std::uint32_t column) const;

private:
    std::string_view text_;
    std::vector<std::size_t> starts_;
};

// The text and the lines of one document; the text is owned, the lines point into it.
struct TextDocument {
    explicit TextDocument(std::string content) : text(std::move(content)), lines(text) {}
    TextDocument(const TextDocument& other) : text(other.text), lines(text) {}
    TextDocument& operator=(const TextDocument&) = delete;
    std::string text;
    TextLines lines;
};

}  // namespace mxkit::lsp
