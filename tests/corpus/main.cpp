// Tests over the shared corpus of real MaterialX documents. Without ../shared/corpus (a user's clone) the
// whole program reports itself skipped, saying why, rather than failing.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>

#include "corpus.h"

int main(int argc, char** argv) {
    std::filesystem::path root = corpusRoot();
    std::error_code ec;
    if (root.empty() || !std::filesystem::is_directory(root / "materialx", ec)) {
        std::printf("skipped: the shared MaterialX corpus is not here (looked for '%s/materialx'; set "
                    "MXKIT_CORPUS_DIR to point at it)\n",
                    root.string().c_str());
        return 77;
    }
    doctest::Context context(argc, argv);
    return context.run();
}
