#pragma once
// Packages as mxlint sees them: a folder holding manifest.json, or an archive (.zip/.mtlz) holding one at
// its top (written by mxflatten --package, docs/mxflatten.md). The linter runs the package/ rules once per
// package, on what this reads through a FileTree (an archive is read in memory, never unpacked): the
// manifest, parsed and checked for form, and the document it names, read as it is (no XInclude expanded,
// no search path: a package must stand alone); for a library package, every .mtlx file it lists as well.
// docs/lint.md, "Packages".

#include <cstdint>
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/archive/file_tree.h"
#include "mxkit/model/diagnostic.h"
#include "mxkit/model/document.h"

namespace mxkit::lint {

inline constexpr const char* kManifestName = "manifest.json";

// One entry of the manifest's "files", with where it is written (the line of its "path").
struct PackageEntry {
    std::string path;
    std::optional<std::uint64_t> size;   // absent when missing or not a non-negative integer
    std::optional<std::string> sha256;   // absent when missing or not a string
    SourceLocation location;
};

// A filename value of the packaged document (or the file= of an implementation), fileprefix folded.
struct PackageReference {
    const Element* element = nullptr;
    std::string attribute;  // "value" or "file"
    std::string value;      // as resolved: fileprefix prepended, [interfacetoken]s substituted
    std::string base;       // the folder, inside the package, of the document holding it ("" for its root)
};

struct PackageContext {
    std::filesystem::path folder;       // the package folder, or the archive
    // Its files; absent when an archive was refused (why is in `refused`: the package is not checked).
    std::optional<FileTree> tree;
    Diagnostics refused;
    std::filesystem::path manifestFile;
    SourceLocation manifestLocation;    // the manifest as a whole (no line)
    // Problems of the manifest's form: malformed JSON (with line:col), a missing or mistyped field, a
    // document that does not exist. Reported by package/manifest.
    std::vector<Diagnostic> manifestProblems;
    std::string document;               // the manifest's "document"; empty when absent
    SourceLocation documentLocation;    // where the manifest names it
    std::vector<PackageEntry> entries;  // the manifest's "files" that have a string "path"
    // The manifest parsed and had a "files" array: what it lists is known (package/unlisted-file says
    // nothing about a package whose manifest lists nothing readable).
    bool filesRead = false;
    std::optional<Document> raw;        // the packaged document, as written; absent when unreadable
    std::filesystem::path documentFile;
    // A library package (the manifest has "library"): its other .mtlx files, as written, in manifest order.
    bool isLibrary = false;
    std::deque<Document> libraryDocuments;
    // The filename values and file= of the document and, for a library, of every .mtlx file it lists.
    std::vector<PackageReference> references;
};

// A folder that holds a manifest.json.
bool isPackageFolder(const std::filesystem::path& folder);
// The package a lint input belongs to: an archive itself, the folder itself, a manifest.json's folder, or
// the folder directly holding a file when that folder is a package. Nothing otherwise.
std::optional<std::filesystem::path> packageFolderOf(const std::filesystem::path& input);

// The manifest of a package folder or archive, as findings name it ("pkg/manifest.json",
// "pkg.zip!/manifest.json").
std::filesystem::path manifestFileOf(const std::filesystem::path& package);

// `folder`: a package folder or an archive.
PackageContext readPackage(const std::filesystem::path& folder);

// A path inside a package (manifest path or filename value), '/'-separated: true when it is absolute
// ("/x", "C:/x", "\\\\server\\x") or, taken relative to `base` (a folder inside the package, '/'-separated,
// "" for its root), leaves the package through "..".
bool escapesPackage(const std::string& path, const std::string& base = "");
// The path of `relative`, taken against `base`, as a '/'-separated path inside the package.
std::string packagePath(const std::string& relative, const std::string& base = "");

}  // namespace mxkit::lint
