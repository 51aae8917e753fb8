#pragma once
// The files of a package or library, in a folder or in an archive (.zip/.mtlz), asked for by name: the
// one way package lint and library loading read either, so that an archive is checked and loaded without
// being unpacked to disk.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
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
    std::optional<std::string> read(const std::string& name, std::string* error = nullptr) const;
    // Lower-case hexadecimal SHA-256 of a file's bytes (a folder's files are streamed, not held).
    std::optional<std::string> sha256(const std::string& name) const;
    // How a message names the file: the folder's or the archive's path, then the name.
    std::filesystem::path displayPath(const std::string& name) const { return root_ / name; }

private:
    std::filesystem::path root_;
    std::shared_ptr<const ArchiveReader> archive_;
    std::vector<std::string> files_;
};

}  // namespace mxkit
