#pragma once
// All-or-nothing output of several files: each is written to a temporary name beside its destination,
// and only when every one of them is complete are they renamed over their destinations. A bake that fails
// anywhere discards the temporaries, so existing files stay untouched and no partial file is left.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/diagnostic.h"

namespace mxkit::bake {

class PendingFiles {
public:
    PendingFiles() = default;
    PendingFiles(const PendingFiles&) = delete;
    PendingFiles& operator=(const PendingFiles&) = delete;
    ~PendingFiles();  // discards whatever was not committed

    // A fresh temporary name beside `destination` (hidden, same folder so the rename is atomic), recorded
    // so that commit() renames it and discard() removes it.
    std::filesystem::path reserve(const std::filesystem::path& destination);
    // Writes text to a reserved temporary; an error diagnostic on failure.
    std::optional<Diagnostic> writeText(const std::filesystem::path& destination, std::string_view text);

    // Renames every temporary over its destination; on the first failure the rest are discarded.
    std::optional<Diagnostic> commit();
    void discard();

    std::size_t size() const { return files_.size(); }

private:
    struct File {
        std::filesystem::path temporary, destination;
    };
    std::vector<File> files_;
};

}  // namespace mxkit::bake
