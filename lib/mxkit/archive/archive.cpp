#include "mxkit/archive/archive.h"

#include <algorithm>
#include <mutex>
#include <set>
#include <vector>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/core.h>
#include <zip.h>

namespace mxkit {

namespace fs = std::filesystem;

namespace {

Diagnostic archiveError(const fs::path& file, std::string message) {
    SourceLocation where;
    where.file = std::make_shared<const std::string>(file.string());
    return Diagnostic{Severity::Error, "archive/refused", std::move(message), std::move(where), {}};
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool storedAsIs(const std::string& name) {
    std::string extension = lower(fs::path(name).extension().string());
    return extension == ".png" || extension == ".jpg" || extension == ".jpeg" || extension == ".exr" || extension == ".tx";
}

// Why an entry name may not be used, or nothing when it may.
std::optional<std::string> badName(const std::string& name) {
    if (name.empty()) return "an entry has an empty name";
    if (name.find('\\') != std::string::npos) return "entry '" + name + "' holds a backslash";
    if (name[0] == '/') return "entry '" + name + "' has an absolute name";
    if (name.size() >= 2 && std::isalpha(static_cast<unsigned char>(name[0])) && name[1] == ':')
        return "entry '" + name + "' has an absolute name (a drive letter)";
    std::size_t start = 0;
    while (start <= name.size()) {
        std::size_t slash = name.find('/', start);
        std::string part = name.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        if (part == "..") return "entry '" + name + "' leaves the archive with '..'";
        if (slash == std::string::npos) break;
        start = slash + 1;
    }
    return std::nullopt;
}

}  // namespace

bool isArchivePath(const fs::path& path) {
    std::string extension = lower(path.extension().string());
    return extension == ".zip" || extension == ".mtlz";
}

std::optional<Diagnostic> writeArchive(const fs::path& out, const std::vector<ArchiveMember>& members) {
    fs::path temporary = out.parent_path() / ("." + out.filename().string() + ".mxkit-" + std::to_string(::getpid()));
    int code = 0;
    zip_t* archive = zip_open(temporary.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
    if (!archive) {
        zip_error_t error;
        zip_error_init_with_code(&error, code);
        Diagnostic d = archiveError(out, fmt::format("cannot create the archive: {}", zip_error_strerror(&error)));
        zip_error_fini(&error);
        return d;
    }
    auto fail = [&](std::string message) {
        zip_discard(archive);
        std::error_code ignored;
        fs::remove(temporary, ignored);
        Diagnostic d = archiveError(out, std::move(message));
        d.code = "archive/write";
        return d;
    };
    for (const ArchiveMember& member : members) {
        zip_source_t* source = zip_source_file(archive, member.source.c_str(), 0, -1);
        if (!source) return fail(fmt::format("cannot read '{}': {}", member.source.string(), zip_strerror(archive)));
        zip_int64_t index = zip_file_add(archive, member.name.c_str(), source, ZIP_FL_ENC_UTF_8);
        if (index < 0) {
            zip_source_free(source);
            return fail(fmt::format("cannot add '{}': {}", member.name, zip_strerror(archive)));
        }
        auto i = static_cast<zip_uint64_t>(index);
        // 1980-01-01 00:00:00, the first instant a zip can hold, given in DOS form so that no time zone
        // enters; mode 0644 for a regular file, whatever the source's.
        if (zip_file_set_dostime(archive, i, 0, (1 << 5) | 1, 0) != 0 ||
            zip_file_set_external_attributes(archive, i, 0, ZIP_OPSYS_UNIX, (S_IFREG | 0644u) << 16) != 0 ||
            zip_set_file_compression(archive, i, storedAsIs(member.name) ? ZIP_CM_STORE : ZIP_CM_DEFLATE, 9) != 0)
            return fail(fmt::format("cannot add '{}': {}", member.name, zip_strerror(archive)));
    }
    if (zip_close(archive) != 0) return fail(fmt::format("cannot write the archive: {}", zip_strerror(archive)));
    std::error_code ec;
    fs::rename(temporary, out, ec);
    if (ec) {
        fs::remove(temporary, ec);
        Diagnostic d = archiveError(out, "cannot rename the archive into place: " + ec.message());
        d.code = "archive/write";
        return d;
    }
    return std::nullopt;
}

struct ArchiveReader::Handle {
    zip_t* archive = nullptr;
    // libzip reads one entry of an archive at a time: readers on several threads (lint) take turns.
    std::mutex reading;
    ~Handle() {
        if (archive) zip_discard(archive);
    }
};

ArchiveReader::~ArchiveReader() = default;
ArchiveReader::ArchiveReader(ArchiveReader&&) noexcept = default;
ArchiveReader& ArchiveReader::operator=(ArchiveReader&&) noexcept = default;

ArchiveReader::Opened ArchiveReader::open(const fs::path& file, const ArchiveLimits& limits) {
    Opened result;
    auto refuse = [&](std::string message) {
        result.diagnostics.push_back(archiveError(file, std::move(message)));
        return std::move(result);
    };
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return refuse("not a readable file");
    int code = 0;
    // ZIP_CHECKCONS: the local headers must agree with the central directory (a second, different name or
    // size hidden in a local header is a classic trick).
    zip_t* archive = zip_open(file.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &code);
    if (!archive) {
        // libzip itself refuses a central directory naming one entry twice.
        if (code == ZIP_ER_EXISTS) return refuse("two of its entries have the same name");
        zip_error_t error;
        zip_error_init_with_code(&error, code);
        std::string message = fmt::format("not a readable zip archive: {}", zip_error_strerror(&error));
        zip_error_fini(&error);
        return refuse(message);
    }
    ArchiveReader reader;
    reader.handle_ = std::make_unique<Handle>();
    reader.handle_->archive = archive;
    reader.file_ = file;

    zip_int64_t count = zip_get_num_entries(archive, 0);
    if (count < 0 || static_cast<std::uint64_t>(count) > limits.maxEntries)
        return refuse(fmt::format("it has {} entries, more than the {} allowed", count, limits.maxEntries));
    std::set<std::string> seen;
    std::uint64_t total = 0;
    for (zip_uint64_t i = 0; i < static_cast<zip_uint64_t>(count); ++i) {
        zip_stat_t st;
        zip_stat_init(&st);
        if (zip_stat_index(archive, i, ZIP_FL_ENC_RAW, &st) != 0 || !(st.valid & ZIP_STAT_NAME))
            return refuse(fmt::format("entry {} cannot be read: {}", i, zip_strerror(archive)));
        std::string name = st.name;
        if (std::optional<std::string> why = badName(name)) return refuse(*why);
        zip_uint8_t system = 0;
        zip_uint32_t attributes = 0;
        zip_file_get_external_attributes(archive, i, 0, &system, &attributes);
        bool folder = name.back() == '/';
        if (system == ZIP_OPSYS_UNIX) {
            mode_t mode = static_cast<mode_t>(attributes >> 16);
            if (S_ISLNK(mode)) return refuse("entry '" + name + "' is a symbolic link");
            if (mode != 0 && !S_ISREG(mode) && !S_ISDIR(mode)) return refuse("entry '" + name + "' is not a regular file");
        }
        if ((st.valid & ZIP_STAT_ENCRYPTION_METHOD) && st.encryption_method != ZIP_EM_NONE)
            return refuse("entry '" + name + "' is encrypted");
        std::string normal = fs::path(name).lexically_normal().generic_string();
        if (!normal.empty() && normal.back() == '/') normal.pop_back();
        if (!seen.insert(normal).second) return refuse("entry '" + name + "' appears twice");
        if (folder) continue;
        std::uint64_t size = st.size, compressed = st.comp_size;
        total += size;
        if (total > limits.maxTotalBytes)
            return refuse(fmt::format("its entries hold more than {} bytes uncompressed", limits.maxTotalBytes));
        if (size > limits.ratioExemptBytes && size / std::max<std::uint64_t>(compressed, 1) > limits.maxRatio)
            return refuse(fmt::format("entry '{}' inflates {} bytes to {}, more than {} times (a zip bomb)", name,
                                      compressed, size, limits.maxRatio));
        reader.byName_.emplace(normal, reader.entries_.size());
        reader.entries_.push_back({normal, size});
        reader.indexes_.push_back(i);
    }
    result.archive = std::move(reader);
    return result;
}

const ArchiveEntry* ArchiveReader::find(const std::string& name) const {
    auto found = byName_.find(fs::path(name).lexically_normal().generic_string());
    return found == byName_.end() ? nullptr : &entries_[found->second];
}

bool ArchiveReader::readChunks(const std::string& name, const std::function<void(const char*, std::size_t)>& chunk,
                               std::string* error) const {
    const ArchiveEntry* entry = find(name);
    if (!entry) {
        if (error) *error = "'" + name + "' is not in the archive";
        return false;
    }
    zip_uint64_t index = indexes_[static_cast<std::size_t>(entry - entries_.data())];
    std::lock_guard<std::mutex> lock(handle_->reading);
    zip_file_t* in = zip_fopen_index(handle_->archive, index, 0);
    if (!in) {
        if (error) *error = fmt::format("'{}' cannot be opened: {}", name, zip_strerror(handle_->archive));
        return false;
    }
    // Never more than the declared size: one byte past it is asked for only to see that there is none.
    constexpr std::size_t kPiece = std::size_t(1) << 20;
    std::vector<char> piece(static_cast<std::size_t>(std::min<std::uint64_t>(entry->size + 1, kPiece)));
    std::uint64_t got = 0;
    bool failed = false;
    while (got <= entry->size) {
        std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(piece.size(), entry->size + 1 - got));
        zip_int64_t n = zip_fread(in, piece.data(), want);
        if (n < 0) {
            failed = true;
            break;
        }
        if (n == 0) break;
        got += static_cast<std::uint64_t>(n);
        if (got <= entry->size) chunk(piece.data(), static_cast<std::size_t>(n));
    }
    std::string why = failed ? zip_file_strerror(in) : "";
    zip_fclose(in);
    if (failed || got != entry->size) {
        if (error)
            *error = failed ? fmt::format("'{}' is corrupt: {}", name, why)
                            : fmt::format("'{}' holds {} bytes where its header says {}", name,
                                          got > entry->size ? "more" : std::to_string(got), entry->size);
        return false;
    }
    return true;
}

std::optional<std::string> ArchiveReader::read(const std::string& name, std::string* error, std::uint64_t maxBytes) const {
    const ArchiveEntry* entry = find(name);
    if (entry && entry->size > maxBytes) {
        if (error) *error = fmt::format("'{}' is {} bytes, over the limit of {}", name, entry->size, maxBytes);
        return std::nullopt;
    }
    std::string bytes;
    if (!readChunks(name, [&](const char* data, std::size_t size) { bytes.append(data, size); }, error)) return std::nullopt;
    return bytes;
}

}  // namespace mxkit
