#pragma once
// All-or-nothing output of one or several files: each is written to a temporary name beside its
// destination, and only when every one of them is complete are they renamed over their destinations. A
// tool that fails anywhere discards the temporaries, so existing files stay untouched and no partial file
// is left. A bake's images and documents, mxdiff's pictures, mxlint --fix's edits across a library and
// every single-file write (writeFileAtomically) go through it.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/diagnostic.h"

namespace mxkit {

class PendingFiles {
public:
    PendingFiles() = default;
    PendingFiles(const PendingFiles&) = delete;
    PendingFiles& operator=(const PendingFiles&) = delete;
    ~PendingFiles();  // discards whatever was not committed

    // A fresh temporary name beside `destination` (hidden, in the same folder so that the rename is
    // atomic), recorded so that commit() renames it and discard() removes it. The caller writes it.
    std::filesystem::path reserve(const std::filesystem::path& destination);
    // Writes `text` to a new temporary for `destination` (flushed to disk); an io/write diagnostic naming
    // the destination on failure.
    std::optional<Diagnostic> writeText(const std::filesystem::path& destination, std::string_view text);

    // Renames every temporary over its destination, keeping the permissions of a file it replaces; on
    // the first failure the rest are discarded.
    std::optional<Diagnostic> commit();
    void discard();

    std::size_t size() const { return files_.size(); }

private:
    struct File {
        std::filesystem::path temporary, destination;
    };
    std::vector<File> files_;
};

}  // namespace mxkit
