#pragma once
// Which node libraries are MaterialX's own.
//
// "Core" libraries are the ones every MaterialX application loads by itself — stdlib, pbrlib and bxdf: a
// flattened or baked document may rely on them without including them, and a custom library should not
// XInclude them. The official distribution has a few more library folders (cmlib, nprlib, lights, targets),
// which are MaterialX's own without being loaded everywhere.

#include <filesystem>
#include <string_view>

namespace mxkit {

// True for a core library folder name: "stdlib", "pbrlib", "bxdf".
bool isCoreLibraryName(std::string_view folderName);

// True for any of the official distribution's library folders: the core ones, cmlib, nprlib, lights,
// targets.
bool isOfficialLibraryName(std::string_view folderName);

// True when a file lies in a core library: some folder on its path is named as one ("libraries/stdlib/
// stdlib_defs.mtlx", "stdlib/genglsl/x.mtlx"). Works on the path as written, resolved or not, so that an
// XInclude of "stdlib/stdlib_defs.mtlx" is recognised even where the file is not on disk.
bool isCoreLibraryFile(const std::filesystem::path& file);

class LibrarySet;
struct Element;
// True when a top-level element of the set was loaded from a core library: only the folders from its root
// down count, so a checkout under ~/stdlib/ does not make a studio library core.
bool isInCoreLibrary(const LibrarySet& set, const Element* element);

}  // namespace mxkit
