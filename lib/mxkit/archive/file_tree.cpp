#include "mxkit/archive/file_tree.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include <sys/stat.h>

#include "mxkit/archive/sha256.h"

namespace mxkit {

namespace fs = std::filesystem;

namespace {

// A name as the tree knows it; nothing for one that is absolute or climbs out of the root.
std::optional<std::string> inside(const std::string& name) {
    fs::path p(name);
    if (p.is_absolute() || name.empty() || name[0] == '/' || name[0] == '\\') return std::nullopt;
    std::string normal = p.lexically_normal().generic_string();
    if (normal == ".." || normal.rfind("../", 0) == 0) return std::nullopt;
    return normal;
}

}  // namespace

std::optional<FileTree> FileTree::open(const fs::path& root, Diagnostics& diagnostics, const ArchiveLimits& limits) {
    FileTree tree;
    tree.root_ = root;
    std::error_code ec;
    if (isArchivePath(root) && !fs::is_directory(root, ec)) {
        ArchiveReader::Opened opened = ArchiveReader::open(root, limits);
        if (!opened.archive) {
            for (Diagnostic& d : opened.diagnostics) diagnostics.push_back(std::move(d));
            return std::nullopt;
        }
        tree.archive_ = std::make_shared<const ArchiveReader>(std::move(*opened.archive));
        for (const ArchiveEntry& entry : tree.archive_->entries()) tree.files_.push_back(entry.name);
    } else {
        if (!fs::is_directory(root, ec)) return std::nullopt;
        for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
             !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
            std::error_code fileEc;
            if (!it->is_directory(fileEc)) tree.files_.push_back(it->path().lexically_relative(root).generic_string());
        }
    }
    std::sort(tree.files_.begin(), tree.files_.end());
    return tree;
}

bool FileTree::isFile(const std::string& name) const {
    std::optional<std::string> normal = inside(name);
    if (!normal) return false;
    if (archive_) return archive_->find(*normal) != nullptr;
    std::error_code ec;
    return fs::is_regular_file(root_ / *normal, ec);
}

std::optional<std::uint64_t> FileTree::size(const std::string& name) const {
    std::optional<std::string> normal = inside(name);
    if (!normal) return std::nullopt;
    if (archive_) {
        const ArchiveEntry* entry = archive_->find(*normal);
        return entry ? std::optional<std::uint64_t>(entry->size) : std::nullopt;
    }
    std::error_code ec;
    std::uintmax_t bytes = fs::file_size(root_ / *normal, ec);
    return ec ? std::nullopt : std::optional<std::uint64_t>(bytes);
}

std::optional<std::string> FileTree::read(const std::string& name, std::string* error, std::uint64_t maxBytes) const {
    std::optional<std::string> normal = inside(name);
    if (!normal) {
        if (error) *error = "'" + name + "' is outside '" + root_.string() + "'";
        return std::nullopt;
    }
    if (archive_) return archive_->read(*normal, error, maxBytes);
    return readFileBytes(root_ / *normal, error, maxBytes);
}

std::optional<std::string> FileTree::sha256(const std::string& name) const {
    std::optional<std::string> normal = inside(name);
    if (!normal) return std::nullopt;
    if (!archive_) return sha256HexOfFile(root_ / *normal);
    Sha256 digest;
    if (!archive_->readChunks(*normal, [&](const char* data, std::size_t size) { digest.update(data, size); })) return std::nullopt;
    return digest.finishHex();
}

fs::path FileTree::displayPath(const std::string& name) const {
    return archive_ ? archiveMemberPath(root_, name) : root_ / name;
}

fs::path archiveMemberPath(const fs::path& archive, const std::string& entry) {
    return fs::path(archive.native() + std::string(kArchiveMemberSeparator) + entry);
}

std::optional<ArchiveMemberPath> splitArchiveMemberPath(const fs::path& path) {
    const std::string& text = path.native();
    for (std::size_t bang = text.find('!'); bang != std::string::npos; bang = text.find('!', bang + 1)) {
        bool separator = bang + 1 == text.size() || text[bang + 1] == '/';
        if (!separator || !isArchivePath(fs::path(text.substr(0, bang)))) continue;
        std::string entry = bang + 1 < text.size() ? text.substr(bang + 2) : std::string();
        while (!entry.empty() && entry.back() == '/') entry.pop_back();
        return ArchiveMemberPath{fs::path(text.substr(0, bang)), std::move(entry)};
    }
    return std::nullopt;
}

namespace {

struct SharedArchive {
    std::int64_t size = -1, modified = 0;
    std::shared_ptr<const FileTree> tree;
};

}  // namespace

std::shared_ptr<const FileTree> sharedArchive(const fs::path& archive) {
    struct stat st;
    if (!isArchivePath(archive) || ::stat(archive.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return nullptr;
    std::int64_t modified = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    static std::mutex mutex;
    static std::map<fs::path, SharedArchive> opened;
    std::lock_guard<std::mutex> lock(mutex);
    SharedArchive& known = opened[fs::absolute(archive).lexically_normal()];
    if (known.size != static_cast<std::int64_t>(st.st_size) || known.modified != modified) {
        Diagnostics refused;
        std::optional<FileTree> tree = FileTree::open(archive, refused);
        known = {static_cast<std::int64_t>(st.st_size), modified, tree ? std::make_shared<const FileTree>(std::move(*tree)) : nullptr};
    }
    return known.tree;
}

bool isArchiveMemberFile(const fs::path& path) {
    std::optional<ArchiveMemberPath> member = splitArchiveMemberPath(path);
    if (!member) return false;
    std::shared_ptr<const FileTree> tree = sharedArchive(member->archive);
    return tree && tree->isFile(member->entry);
}

std::optional<std::string> readArchiveMember(const fs::path& path, std::string* error, std::uint64_t maxBytes) {
    std::optional<ArchiveMemberPath> member = splitArchiveMemberPath(path);
    std::shared_ptr<const FileTree> tree = member ? sharedArchive(member->archive) : nullptr;
    if (!tree) {
        if (error) *error = "'" + path.string() + "' names no entry of a readable archive";
        return std::nullopt;
    }
    return tree->read(member->entry, error, maxBytes);
}

std::optional<std::string> readFileBytes(const fs::path& path, std::string* error, std::uint64_t maxBytes) {
    if (path.native().find('!') != std::string::npos && splitArchiveMemberPath(path)) return readArchiveMember(path, error, maxBytes);
    std::error_code ec;
    std::uintmax_t size = fs::file_size(path, ec);
    if (ec || !std::ifstream(path, std::ios::binary)) {
        if (error) *error = "cannot read '" + path.string() + "'" + (ec ? ": " + ec.message() : std::string());
        return std::nullopt;
    }
    if (size > maxBytes) {
        if (error) *error = "'" + path.string() + "' is " + std::to_string(size) + " bytes, over the limit of " + std::to_string(maxBytes);
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

}  // namespace mxkit
