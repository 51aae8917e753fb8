#pragma once
// The files of a package or library, in a folder or in an archive (.zip/.mtlz), asked for by name: the
// one way package lint and library loading read either, so that an archive is checked and loaded without
// being unpacked to disk.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/archive/archive.h"
#include "mxkit/model/diagnostic.h"

namespace mxkit {

class FileTree {
public:
    // A folder, or an archive (isArchivePath) opened and checked; a refused archive gives no tree and the
    // reason in `diagnostics`.
    static std::optional<FileTree> open(const std::filesystem::path& root, Diagnostics& diagnostics,
                                        const ArchiveLimits& limits = {});

    const std::filesystem::path& root() const { return root_; }
    bool isArchive() const { return archive_ != nullptr; }
    // Every file, '/'-separated relative to the root, sorted.
    const std::vector<std::string>& files() const { return files_; }
    bool isFile(const std::string& name) const;
    std::optional<std::uint64_t> size(const std::string& name) const;
    // The bytes of a file; nothing (and `error` set) when it cannot be read or is larger than `maxBytes`,
    // which is checked before anything is read.
    std::optional<std::string> read(const std::string& name, std::string* error = nullptr,
                                    std::uint64_t maxBytes = UINT64_MAX) const;
    // Lower-case hexadecimal SHA-256 of a file's bytes (streamed, never held whole).
    std::optional<std::string> sha256(const std::string& name) const;
    // How a message, a location and every reader name the file: the folder's path then the name, or for an
    // archive archiveMemberPath ("pkg.zip!/mylib/mylib_defs.mtlx").
    std::filesystem::path displayPath(const std::string& name) const;

private:
    std::filesystem::path root_;
    std::shared_ptr<const ArchiveReader> archive_;
    std::vector<std::string> files_;
};

// Files inside an archive are named "<archive>!/<entry>" ("pkg.zip!/mylib/mylib_defs.mtlx", the spelling of
// a jar: URL's entries): in messages and locations, and as paths that mxkit's readers take as they take a
// file on disk (documents, XIncludes and search paths, filename references and their tiles, images). The
// "!" keeps a member apart from a file of a folder that happens to be named "pkg.zip".
inline constexpr std::string_view kArchiveMemberSeparator = "!/";
std::filesystem::path archiveMemberPath(const std::filesystem::path& archive, const std::string& entry);

struct ArchiveMemberPath {
    std::filesystem::path archive;  // as spelled in the path
    std::string entry;              // '/'-separated inside it; "" for the archive's top ("pkg.zip!")
};
// The archive and entry a path names: split after the first name ending in .zip or .mtlz (isArchivePath)
// that is followed by "!/" or ends the path with "!". Nothing for any other path (one stat's worth of text
// search, so that readers can ask on every path they fail to find on disk).
std::optional<ArchiveMemberPath> splitArchiveMemberPath(const std::filesystem::path& path);

// An archive opened and checked (ArchiveReader::open) once per process, for as long as its file keeps its
// size and modification time: what the readers above share, as the library cache shares documents. Null
// when it is not an archive or is refused (why is for the package check and library loading to say).
std::shared_ptr<const FileTree> sharedArchive(const std::filesystem::path& archive);
// A member named by a path: whether it is a file, and its bytes (nothing, `error` set, when it cannot be
// read or is larger than `maxBytes`, which is checked before anything is read).
bool isArchiveMemberFile(const std::filesystem::path& path);
std::optional<std::string> readArchiveMember(const std::filesystem::path& path, std::string* error = nullptr,
                                             std::uint64_t maxBytes = UINT64_MAX);
// The bytes of a file on disk or, when the path names one, of an archive's entry.
std::optional<std::string> readFileBytes(const std::filesystem::path& path, std::string* error = nullptr,
                                         std::uint64_t maxBytes = UINT64_MAX);

}  // namespace mxkit
