#pragma once
// Reading .mtlx text into the document model (one file; XIncludes are expanded by resolve/loader.h).

#include <cstddef>
#include <cstdint>
#include <vector>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "mxkit/model/diagnostic.h"
#include "mxkit/model/document.h"

namespace mxkit {

// Explicit limits, each reported with its own message when a document exceeds it.
struct ReadLimits {
    std::size_t maxElementDepth = 256;              // MaterialX documents nest a handful of levels
    std::size_t maxFileBytes = std::size_t(1) << 30;  // 1 GiB
};

struct ReadResult {
    std::optional<Document> document;  // absent when the text could not be read as a MaterialX document
    Diagnostics diagnostics;           // errors that stopped reading, and warnings
};

// The io/too-large error for a file of `size` bytes over limits.maxFileBytes, at `path` (checked before a
// reader takes memory for the text).
Diagnostic fileTooLarge(const std::string& path, std::uint64_t size, const ReadLimits& limits);

// `path` names the text in every location; it need not exist on disk.
ReadResult readDocumentFromString(std::string_view text, const std::string& path, const ReadLimits& limits = {});
ReadResult readDocumentFromFile(const std::filesystem::path& path, const ReadLimits& limits = {});

// Maps byte offsets in a text to 1-based line and column (columns count UTF-8 code points).
class LineTable {
public:
    explicit LineTable(std::string_view text);
    // When the caller knows already whether every byte is below 0x80 (the reader checks that first).
    LineTable(std::string_view text, bool ascii);
    struct Position {
        std::uint32_t line;
        std::uint32_t column;
    };
    Position locate(std::size_t offset) const;

private:
    std::string_view text_;
    std::vector<std::size_t> lineStarts_;
    bool ascii_ = false;  // every byte below 0x80: a column is then an offset within the line
    // Locations are asked for in document order; remembering the last answer keeps long lines linear
    // and makes the next line a step forward rather than a search.
    mutable std::size_t lastOffset_ = 0;
    mutable std::size_t lastLineIndex_ = 0;
    mutable Position lastPosition_{1, 1};
};

}  // namespace mxkit
