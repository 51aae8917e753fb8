#pragma once
// Where mxkit's own code runs from, which is where it finds what is installed with it (the embedded
// libraries, the image plugin). A program linking libmxkit runs it from libmxkit; mxkit's tools, tests and
// benchmarks have it compiled in (they use the internals, which libmxkit does not export), and so run it
// from their own executable.

#include <filesystem>

namespace mxkit {

struct CodeLocation {
    std::filesystem::path file;  // absolute; empty when it could not be read
    bool program = false;        // `file` is the running executable, not a shared library
};

// Worked out once per process.
const CodeLocation& codeLocation();

// The installed layout's library folder (<prefix>/lib, where libmxkit and its image plugin are) seen from
// `location`: its own folder for libmxkit, the sibling library folder for a program in <prefix>/bin, as
// the build tree has them too (build/lib beside build/apps).
std::filesystem::path installedLibraryFolder(const CodeLocation& location);

}  // namespace mxkit
