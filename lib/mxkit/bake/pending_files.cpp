#include "mxkit/bake/pending_files.h"

#include <atomic>
#include <cctype>
#include <string>
#include <fstream>
#include <unistd.h>

namespace mxkit::bake {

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

Diagnostic fileError(const std::filesystem::path& path, const std::string& message) {
    Diagnostic d;
    d.severity = Severity::Error;
    d.code = "bake/write";
    d.message = message;
    d.location.file = std::make_shared<const std::string>(path.string());
    return d;
}
}  // namespace

PendingFiles::~PendingFiles() { discard(); }

std::filesystem::path PendingFiles::reserve(const std::filesystem::path& destination) {
    std::filesystem::path temporary = destination.parent_path() /
        ("." + destination.filename().string() + ".mxbake-" + hostName() + "-" + std::to_string(::getpid()) + "-" +
         std::to_string(counter.fetch_add(1)) + ".tmp");
    files_.push_back({temporary, destination});
    return temporary;
}

std::optional<Diagnostic> PendingFiles::writeText(const std::filesystem::path& destination, std::string_view text) {
    std::filesystem::path temporary = reserve(destination);
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (out) out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) return fileError(destination, "cannot write '" + destination.string() + "'");
    return std::nullopt;
}

std::optional<Diagnostic> PendingFiles::commit() {
    for (std::size_t i = 0; i < files_.size(); ++i) {
        std::error_code ec;
        std::filesystem::rename(files_[i].temporary, files_[i].destination, ec);
        if (ec) {
            Diagnostic d = fileError(files_[i].destination,
                                     "cannot rename the finished file to '" + files_[i].destination.string() + "': " + ec.message());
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

}  // namespace mxkit::bake
