#pragma once
// Who a change affects: the nodes and materials of given documents that use a nodedef with a breaking or
// look change.

#include <filesystem>
#include <vector>

#include "mxkit/diff/change.h"
#include "mxkit/diff/interface.h"
#include "mxkit/diff/version.h"
#include "mxkit/model/diagnostic.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit::diff {

// Fills Change::affected for every breaking or look change about a nodedef: each node of `documents` (files
// or folders of .mtlx files) that resolves to it in OLD — where the documents worked — and each material
// whose shaders reach such a node through their connections. Problems reading a document are returned.
Diagnostics markAffected(std::vector<Change>& changes, const InterfaceDiff& interface, const LibraryVersion& oldVersion,
                         const std::vector<std::filesystem::path>& documents, const SearchPath& searchPath);

}  // namespace mxkit::diff
