#pragma once
// The one way mxkit names a file for "is this the same file?": its canonical path.

#include <filesystem>

namespace mxkit {

// The path with symlinks resolved and '.'/'..' removed (std::filesystem::weakly_canonical: for a path that
// does not exist, the canonical form of its longest existing prefix, then the rest), or the absolute,
// lexically normal path when resolving fails.
//
// Remembered for the process, by absolute path: resolving costs a readlink per path component, and a lint of
// many files asks about the same few files and folders thousands of times (a corpus lint made ~10,000 such
// calls, a third of its run time). Links are taken not to change while a process runs.
std::filesystem::path canonicalPath(const std::filesystem::path& path);

// The absolute, lexically normal spelling of a path, links left as they are (the path itself when the
// working folder cannot be read): how a located file is named to the user and in written documents.
std::filesystem::path absoluteNormal(const std::filesystem::path& path);

}  // namespace mxkit
