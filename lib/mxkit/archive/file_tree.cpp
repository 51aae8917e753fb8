#include "mxkit/archive/file_tree.h"

#include <algorithm>
#include <fstream>
#include <sstream>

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

std::optional<std::string> FileTree::read(const std::string& name, std::string* error) const {
    std::optional<std::string> normal = inside(name);
    if (!normal) {
        if (error) *error = "'" + name + "' is outside '" + root_.string() + "'";
        return std::nullopt;
    }
    if (archive_) return archive_->read(*normal, error);
    std::ifstream in(root_ / *normal, std::ios::binary);
    if (!in) {
        if (error) *error = "cannot read '" + (root_ / *normal).string() + "'";
        return std::nullopt;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

std::optional<std::string> FileTree::sha256(const std::string& name) const {
    std::optional<std::string> normal = inside(name);
    if (!normal) return std::nullopt;
    if (!archive_) return sha256HexOfFile(root_ / *normal);
    std::optional<std::string> bytes = archive_->read(*normal);
    return bytes ? std::optional<std::string>(sha256Hex(*bytes)) : std::nullopt;
}

}  // namespace mxkit
