#pragma once
// A package's manifest.json: the document it holds and every file in it, each with its size and SHA-256,
// so that a receiver can check the package is complete and unchanged (schemas/manifest.schema.json).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mxkit {

struct ManifestEntry {
    std::string path;    // inside the package, '/'-separated, relative to its folder
    std::uint64_t size = 0;
    std::string sha256;  // lower-case hexadecimal
    std::string source;  // the file it was copied from, relative to the input document's folder
};

// A library package's description of the library it holds.
struct ManifestNodeDef {
    std::string name, node, version;  // version empty when unversioned
};
struct ManifestLibrary {
    std::string name;                    // the library folder's name
    std::vector<ManifestNodeDef> nodedefs;
    std::vector<std::string> targets;    // those packaged: the chosen ones, else every one implemented
};

struct Manifest {
    std::string document;  // the package's .mtlx, as a path inside the package (a library: its definitions file)
    std::vector<ManifestEntry> files;
    std::optional<ManifestLibrary> library;  // library packages only
    std::string tool;      // "mxflatten <version>"; library packages only
};

// The JSON text: keys sorted, files sorted by path, two-space indentation, a final newline; no timestamps,
// so that the same package always has the same manifest.
std::string manifestToJson(const Manifest& manifest);

}  // namespace mxkit
