#pragma once
// Where the embedded libraries (the project's libraries/ folder) are on this machine.

#include <filesystem>
#include <optional>

namespace mxkit {

// The embedded library root: <prefix>/share/mxkit/libraries beside an installed tool; for a tool run from
// the build tree, the source tree's libraries/. MXKIT_LIBRARIES_DIR in the environment overrides both.
// Nothing when none of them exists.
std::optional<std::filesystem::path> embeddedLibraryRoot();

}  // namespace mxkit
