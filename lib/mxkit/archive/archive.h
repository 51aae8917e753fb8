#pragma once
// Zip archives (.zip, .mtlz) through libzip: written deterministically, read in memory after every entry
// has been checked, so that a hostile archive is refused before anything of it is used or written.
//
// Writing: entries in the order given (the caller puts the document or library first, as the .mtlz
// proposal asks, then the rest sorted), every timestamp 1980-01-01 00:00, every entry a regular file
// with mode 0644, no extra fields: the same files give the same bytes on any machine, in any time zone.
// Formats that are compressed already (.png, .jpg, .jpeg, .exr, .tx) are stored, everything else deflated.
// The archive is written to a temporary file beside it and renamed into place when complete.
//
// Reading refuses (with a message naming the entry) an archive that is not a zip or is inconsistent, and
// one with an entry whose name is absolute ("/x", "C:x", "\\x"), holds a backslash, or climbs
// with ".."; a symlink or other non-regular entry; an encrypted entry; two entries of the same name; more
// entries, or more bytes uncompressed, than the limits; an entry that inflates more than
// ArchiveLimits::maxRatio times its compressed size (a zip bomb). An entry's data is never read past the
// size its header declares.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/model/diagnostic.h"

namespace mxkit {

// True for a path ending in .zip or .mtlz (case-insensitive): the tools take it for an archive.
bool isArchivePath(const std::filesystem::path& path);

struct ArchiveMember {
    std::string name;              // inside the archive, '/'-separated
    std::filesystem::path source;  // the file its bytes are read from
};

// Writes `members` as a zip at `out` (replacing it). Nothing is left at `out` on failure.
std::optional<Diagnostic> writeArchive(const std::filesystem::path& out, const std::vector<ArchiveMember>& members);

struct ArchiveLimits {
    std::uint64_t maxEntries = 100000;
    std::uint64_t maxTotalBytes = std::uint64_t(16) << 30;  // all entries, uncompressed
    // Entries up to this size are not held to maxRatio (a small text may compress very well).
    std::uint64_t ratioExemptBytes = std::uint64_t(1) << 20;
    std::uint64_t maxRatio = 200;
};

struct ArchiveEntry {
    std::string name;  // as checked: '/'-separated, relative, no ".." (a folder entry is not listed)
    std::uint64_t size = 0;
};

class ArchiveReader {
public:
    ~ArchiveReader();
    ArchiveReader(ArchiveReader&&) noexcept;
    ArchiveReader& operator=(ArchiveReader&&) noexcept;

    struct Opened;
    // Opens and checks `file`; on refusal, the result holds no reader and an error naming the problem.
    static Opened open(const std::filesystem::path& file, const ArchiveLimits& limits = {});

    const std::filesystem::path& file() const { return file_; }
    // The file entries, in archive order.
    const std::vector<ArchiveEntry>& entries() const { return entries_; }
    const ArchiveEntry* find(const std::string& name) const;
    // The bytes of an entry; nothing (and `error` set) when it is absent, its header declares more than
    // `maxBytes` (refused before anything is read or allocated) or its data is corrupt. Memory grows with
    // the data actually inflated, never to a declared size the data does not back.
    std::optional<std::string> read(const std::string& name, std::string* error = nullptr,
                                    std::uint64_t maxBytes = UINT64_MAX) const;
    // The bytes of an entry in pieces (at most 1 MiB each, in order), for hashing without holding it: false
    // (and `error` set) as read() would give nothing.
    bool readChunks(const std::string& name, const std::function<void(const char*, std::size_t)>& chunk,
                    std::string* error = nullptr) const;

private:
    ArchiveReader() = default;
    struct Handle;
    std::unique_ptr<Handle> handle_;
    std::filesystem::path file_;
    std::vector<ArchiveEntry> entries_;
    std::vector<std::uint64_t> indexes_;  // libzip's index of each entry
    std::map<std::string, std::size_t, std::less<>> byName_;  // entry by name: package lint asks for each
};

struct ArchiveReader::Opened {
    std::optional<ArchiveReader> archive;
    Diagnostics diagnostics;
};

}  // namespace mxkit
