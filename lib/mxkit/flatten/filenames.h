#pragma once
// Filename values while a document is flattened. First every value is made absolute (rebaseFilenames):
// resolved and located as every tool reads it (semantics/file_reference.h: fileprefix folded in, [tokens]
// with a known value substituted, located from the file that holds it) — so values keep meaning the same file wherever their element moves (inlined, flattened,
// packaged). Then writeFilenames puts them in the form the output asks for.

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/model/diagnostic.h"
#include "mxkit/model/document.h"
#include "mxkit/semantics/file_reference.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit {

// The files a located reference stands for: the file itself (as tile 1001), or every tile of a pattern
// that exists (resolve/filename.h, existingTiles).
std::vector<FileTile> filesOfReference(const std::filesystem::path& reference);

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
