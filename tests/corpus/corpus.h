#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

// The corpus root (holding materialx/), from MXKIT_CORPUS_DIR; empty when unset.
inline std::filesystem::path corpusRoot() {
    const char* dir = std::getenv("MXKIT_CORPUS_DIR");
    return dir ? std::filesystem::path(dir) : std::filesystem::path();
}

// Every .mtlx below a folder of the corpus, sorted.
inline std::vector<std::filesystem::path> corpusDocuments(const std::filesystem::path& under) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(corpusRoot() / under))
        if (entry.is_regular_file() && entry.path().extension() == ".mtlx") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}
