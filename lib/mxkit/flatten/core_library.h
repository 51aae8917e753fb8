#pragma once
// What "core" means to mxflatten: the libraries every MaterialX application loads by itself — stdlib,
// pbrlib and bxdf. A flattened document may rely on them without including them; everything else (a
// studio library, a document's own definitions) is carried into it.

#include <filesystem>
#include <string_view>

namespace mxkit {

// True for a node library folder name that is core: "stdlib", "pbrlib", "bxdf".
bool isCoreLibraryName(std::string_view folderName);

// True when a file lies in a core library: some folder on its path is named as one ("libraries/stdlib/
// stdlib_defs.mtlx", "stdlib/genglsl/x.mtlx"). Works on the path as written, resolved or not, so that an
// XInclude of "stdlib/stdlib_defs.mtlx" is recognised even where the file is not on disk.
bool isCoreLibraryFile(const std::filesystem::path& file);

}  // namespace mxkit
