// All-or-nothing writes (io/pending_files.h): nothing reaches a destination before commit, a discard
// leaves existing files as they were, and a replaced file keeps its permissions.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include <sys/stat.h>

#include "mxkit/io/pending_files.h"
#include "temp_tree.h"

using namespace mxkit;
using mxkit_test::TempTree;
namespace fs = std::filesystem;

namespace {
std::string contents(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
std::size_t entries(const fs::path& folder) {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(folder), fs::directory_iterator()));
}
}  // namespace

TEST_CASE("PendingFiles writes every file at commit, and none before") {
    TempTree tree;
    tree.write("a.txt", "old a");
    PendingFiles pending;
    REQUIRE_FALSE(pending.writeText(tree.root() / "a.txt", "new a"));
    REQUIRE_FALSE(pending.writeText(tree.root() / "b.txt", "new b"));
    CHECK(contents(tree.root() / "a.txt") == "old a");
    CHECK_FALSE(fs::exists(tree.root() / "b.txt"));
    REQUIRE_FALSE(pending.commit());
    CHECK(contents(tree.root() / "a.txt") == "new a");
    CHECK(contents(tree.root() / "b.txt") == "new b");
    CHECK(entries(tree.root()) == 2);  // no temporary left
}

TEST_CASE("PendingFiles discarded (or destroyed) leaves the files as they were") {
    TempTree tree;
    tree.write("a.txt", "old a");
    {
        PendingFiles pending;
        REQUIRE_FALSE(pending.writeText(tree.root() / "a.txt", "new a"));
    }
    CHECK(contents(tree.root() / "a.txt") == "old a");
    CHECK(entries(tree.root()) == 1);
}

TEST_CASE("PendingFiles keeps the permissions of a file it replaces") {
    TempTree tree;
    tree.write("script.sh", "old");
    ::chmod((tree.root() / "script.sh").c_str(), 0750);
    PendingFiles pending;
    REQUIRE_FALSE(pending.writeText(tree.root() / "script.sh", "new"));
    REQUIRE_FALSE(pending.commit());
    struct stat st;
    REQUIRE(::stat((tree.root() / "script.sh").c_str(), &st) == 0);
    CHECK((st.st_mode & 07777) == 0750);
}

TEST_CASE("PendingFiles reports a folder it cannot write in, naming the destination") {
    TempTree tree;
    PendingFiles pending;
    std::optional<Diagnostic> failed = pending.writeText(tree.root() / "missing" / "a.txt", "x");
    REQUIRE(failed);
    CHECK(failed->code == "io/write");
    CHECK(failed->message.find("missing/a.txt") != std::string::npos);
}
