#pragma once
// Filename values while a document is flattened. First every value is made absolute (rebaseFilenames):
// fileprefix folded in, [tokens] with a known value substituted, and the result located from the file that
// holds it — so values keep meaning the same file wherever their element moves (inlined, flattened,
// packaged). Then writeFilenames puts them in the form the output asks for.

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/model/diagnostic.h"
#include "mxkit/model/document.h"
#include "mxkit/resolve/filename.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit {

// A filename value is "located" when it names something on disk: the file itself, or for a pattern with
// <UDIM> or <UVTILE>, a folder holding at least one of its tiles.
bool isTilePattern(std::string_view filename);

// The absolute, lexically normal path a filename value names, found as locateFile does (absolute, beside
// `documentFile`, then the search path); for a tile pattern the folder searched is the one that holds tiles.
// When it is found nowhere: nothing, and `expected` is set to where it would be beside the document.
std::optional<std::filesystem::path> locateReference(std::string_view filename, const std::string& documentFile,
                                                     const SearchPath& searchPath, std::filesystem::path* expected = nullptr);

// The files a located reference stands for: the file itself, or every tile of a pattern, sorted.
std::vector<std::filesystem::path> filesOfReference(const std::filesystem::path& reference);

// Whether a value is something other than a local path (a URI such as https://... or cmsscheme:...).
bool isUriValue(std::string_view value);

// Rebases one value held by the last element of `path` (fileprefix, tokens, location); the caller stores
// it. A value not found becomes absolute beside its document and gets a warning in `diagnostics`. A value
// still holding [interface] or {host} tokens has its folder (the part before the first token) located
// instead, and stays as written when that folder is found nowhere.
std::string rebaseFilename(const ElementPath& path, const std::map<std::string, std::string>& interfaceTokens,
                           const std::string& documentFile, const SearchPath& searchPath, Diagnostics& diagnostics);

// Rebases every filename value of the document: <input>s (and nodedef inputs) of type filename with a value,
// and the file= of <implementation>s. fileprefix attributes are removed afterwards (folded everywhere).
void rebaseFilenames(Document& document, const SearchPath& searchPath, Diagnostics& diagnostics);

enum class PathStyle { Relative, Absolute };

// Writes every absolute filename value (and implementation file=) relative to `documentDirectory` or leaves
// it absolute; '/' separates folders in both.
void writeFilenames(Document& document, PathStyle style, const std::filesystem::path& documentDirectory);

// Calls `visit` with every filename-valued attribute of the document: filename inputs' value and
// implementations' file.
void forEachFilenameAttribute(Element& root, const std::function<void(Element& owner, Attribute& value)>& visit);

}  // namespace mxkit
