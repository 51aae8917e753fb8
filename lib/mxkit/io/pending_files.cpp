#include "mxkit/io/pending_files.h"

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mxkit {

namespace {
std::atomic<unsigned> counter{0};

// Shards of one bake may run on several machines into one shared folder, often in containers where every
// process has the same small PID: the host name keeps their temporaries apart.
const std::string& hostName() {
    static const std::string name = [] {
        char buffer[256] = {};
        if (::gethostname(buffer, sizeof(buffer) - 1) != 0 || !buffer[0]) return std::string("host");
        std::string out;
        for (const char* c = buffer; *c; ++c) out += (std::isalnum(static_cast<unsigned char>(*c)) || *c == '-') ? *c : '_';
        return out;
    }();
    return name;
}

Diagnostic writeError(const std::filesystem::path& path, const std::string& why) {
    Diagnostic d;
    d.severity = Severity::Error;
    d.code = "io/write";
    d.message = "cannot write '" + path.string() + "': " + why;
    d.location.file = std::make_shared<const std::string>(path.string());
    return d;
}

// The whole of `text` into a new file; errno's message on failure (the file is then removed).
std::optional<std::string> writeNewFile(const std::filesystem::path& file, std::string_view text) {
    int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) return std::string(std::strerror(errno));
    const char* p = text.data();
    std::size_t left = text.size();
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            std::string why = std::strerror(errno);
            ::close(fd);
            ::unlink(file.c_str());
            return why;
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    // Renamed over a file that matters: its contents must be on disk before the name is.
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        std::string why = std::strerror(errno);
        ::unlink(file.c_str());
        return why;
    }
    return std::nullopt;
}
}  // namespace

PendingFiles::~PendingFiles() { discard(); }

std::filesystem::path PendingFiles::reserve(const std::filesystem::path& destination) {
    std::filesystem::path folder = destination.parent_path();
    std::filesystem::path temporary = folder /
        ("." + destination.filename().string() + ".mxkit-" + hostName() + "-" + std::to_string(::getpid()) + "-" +
         std::to_string(counter.fetch_add(1)) + ".tmp");
    files_.push_back({temporary, destination});
    return temporary;
}

std::optional<Diagnostic> PendingFiles::writeText(const std::filesystem::path& destination, std::string_view text) {
    std::filesystem::path temporary = reserve(destination);
    if (std::optional<std::string> why = writeNewFile(temporary, text)) return writeError(destination, *why);
    return std::nullopt;
}

std::optional<Diagnostic> PendingFiles::commit() {
    for (std::size_t i = 0; i < files_.size(); ++i) {
        const File& f = files_[i];
        struct stat existing;
        if (::stat(f.destination.c_str(), &existing) == 0) ::chmod(f.temporary.c_str(), existing.st_mode & 07777);
        if (::rename(f.temporary.c_str(), f.destination.c_str()) != 0) {
            Diagnostic d = writeError(f.destination, std::string("cannot rename the finished file over it: ") + std::strerror(errno));
            files_.erase(files_.begin(), files_.begin() + static_cast<std::ptrdiff_t>(i));
            discard();
            return d;
        }
    }
    files_.clear();
    return std::nullopt;
}

void PendingFiles::discard() {
    for (const File& f : files_) {
        std::error_code ec;
        std::filesystem::remove(f.temporary, ec);
    }
    files_.clear();
}

}  // namespace mxkit
