#pragma once
// Where things are, as the protocol names them: file:// URIs for paths, and ranges for mxkit's
// SourceLocations (which mark where something starts) worked out from the text they point into.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "mxkit/lsp/positions.h"
#include "mxkit/model/source_location.h"

namespace mxkit::lsp {

// The file:// URI of a path (lint/report.h's fileUri, the one SARIF uses), and the path of a file:// URI
// (percent-decoded); nothing for a URI of another scheme or one that names no absolute path.
std::string uriOf(const std::filesystem::path& path);
std::optional<std::filesystem::path> pathOfUri(std::string_view uri);

// The text of a file as the server sees it: the editor's buffer when the file is open, else the file on
// disk; nothing when it cannot be read.
using TextSource = std::function<std::optional<std::string>(const std::filesystem::path&)>;

// The byte span of what starts at `offset`: a tag's '<' and name; a comment; an attribute with its
// value (`name="value"`); else the word or the one character there.
struct Span {
    std::size_t from = 0, to = 0;
};
Span spanAt(std::string_view text, std::size_t offset);
// The span of an attribute's value (inside the quotes) when an attribute name starts at `offset`.
std::optional<Span> attributeValueAt(std::string_view text, std::size_t offset);

// The range of a location in `lines`' text: spanAt its offset; a location with a line but no column is
// the whole line, one with neither the document's start.
Range rangeOf(const TextLines& lines, const SourceLocation& location);

nlohmann::json toJson(const Position& position);
nlohmann::json toJson(const Range& range);
// A protocol Location for a SourceLocation, its range worked out from the file's text; nothing when the
// location names no file.
std::optional<nlohmann::json> locationJson(const SourceLocation& location, const TextSource& texts);

}  // namespace mxkit::lsp
