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

TEST_CASE("canonicalPath: \"..\" after a link is the link's parent, and the files below a \"..\" folder resolve each") {
    mxkit_test::TempTree tree;
    fs::path inner = tree.write("real/sub/inner.mtlx", "<materialx/>");
    fs::path beside = tree.write("real/beside/b.mtlx", "<materialx/>");
    fs::path other = tree.write("real/beside/deeper/c.mtlx", "<materialx/>");
    std::error_code ec;
    fs::create_directory_symlink(tree / "real" / "sub", tree / "link", ec);
    if (!ec) {
        // tree/link/.. is tree/real, not tree: the part up to ".." is resolved whole.
        CHECK(canonicalPath(tree / "link/../beside/b.mtlx") == fs::canonical(beside));
        CHECK(canonicalPath(tree / "link/../beside/deeper/c.mtlx") == fs::canonical(other));
        CHECK(canonicalPath(tree / "link/inner.mtlx") == fs::canonical(inner));
    }
    // Several files below one folder spelled with "..": each its own answer, the folder's part shared.
    CHECK(canonicalPath(tree / "real/sub/../beside/b.mtlx") == fs::canonical(beside));
    CHECK(canonicalPath(tree / "real/sub/../beside/deeper/c.mtlx") == fs::canonical(other));
    CHECK(canonicalPath(tree / "real/sub/..") == fs::canonical(tree / "real"));
    CHECK(canonicalPath(tree / "real/sub/../beside/missing.mtlx") == fs::canonical(tree / "real/beside") / "missing.mtlx");
    // A doubled slash after the "..": still one name.
    CHECK(canonicalPath(fs::path((tree / "real/sub/..").string() + "//beside/b.mtlx")) == fs::canonical(beside));
}

TEST_CASE("canonicalPath: a folder with a trailing slash is the folder") {
    mxkit_test::TempTree tree;
    tree.write("libs/a/a_defs.mtlx", "<materialx/>");
    fs::path real = fs::canonical(tree / "libs");
    CHECK(canonicalPath(tree / "libs") == real);
    CHECK(canonicalPath(fs::path((tree / "libs").string() + "/")) == real);
    CHECK(canonicalPath(fs::path((tree / "libs/a/..").string() + "/")) == real);
    CHECK(canonicalPath(fs::path((tree / "libs/a/../").string() + "//")) == real);
    CHECK(canonicalPath("/") == fs::path("/"));
}
