// canonicalPath: one name per file, however the path to it is spelled; remembered per process.
#include <doctest/doctest.h>

#include <filesystem>
#include <system_error>

#include "mxkit/resolve/canonical_path.h"
#include "temp_tree.h"

namespace fs = std::filesystem;
using mxkit::canonicalPath;

TEST_CASE("canonicalPath: spellings of one file give one name") {
    mxkit_test::TempTree tree;
    fs::path file = tree.write("lib/a.mtlx", "<materialx/>");
    fs::path real = fs::canonical(file);
    CHECK(canonicalPath(file) == real);
    CHECK(canonicalPath(tree / "lib/../lib/./a.mtlx") == real);
    // Asked again, by either spelling: the same answer (the second comes from what was remembered).
    CHECK(canonicalPath(file) == real);
    CHECK(canonicalPath(tree / "lib/../lib/./a.mtlx") == real);
}

TEST_CASE("canonicalPath: links are resolved - a path that does not exist keeps its missing part") {
    mxkit_test::TempTree tree;
    fs::path file = tree.write("real/a.mtlx", "<materialx/>");
    std::error_code ec;
    fs::create_directory_symlink(tree / "real", tree / "alias", ec);
    if (!ec) CHECK(canonicalPath(tree / "alias/a.mtlx") == fs::canonical(file));
    // The existing prefix resolved, the rest taken lexically.
    CHECK(canonicalPath(tree / "real/missing/../b.mtlx") == fs::canonical(tree / "real") / "b.mtlx");
}

TEST_CASE("canonicalPath: a relative path is taken from the working folder") {
    mxkit_test::TempTree tree;
    tree.write("x.mtlx", "<materialx/>");
    fs::path before = fs::current_path();
    fs::current_path(tree.root());
    fs::path relative = canonicalPath("x.mtlx");
    fs::current_path(before);
    CHECK(relative == fs::canonical(tree / "x.mtlx"));
}
