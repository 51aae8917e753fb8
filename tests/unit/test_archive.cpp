// Archives: hostile ones (zip-slip and absolute names, symlinks, a zip bomb, duplicate entries) are refused
// with a message, by the reader and therefore by library loading and package lint, and nothing is written.
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <zip.h>

#include "flatten_helpers.h"

#include "mxkit/archive/archive.h"
#include "mxkit/archive/file_tree.h"
#include "mxkit/lint/linter.h"

using namespace mxkit;
using namespace flattentest;

namespace {

struct Entry {
    std::string name;
    std::string bytes;
    mode_t mode = S_IFREG | 0644;
};

// An archive made with libzip directly, which writes whatever it is given: names and modes mxkit's own
// writer never produces.
void craft(const fs::path& out, const std::vector<Entry>& entries) {
    int code = 0;
    zip_t* archive = zip_open(out.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
    REQUIRE(archive);
    for (const Entry& e : entries) {
        zip_source_t* source = zip_source_buffer(archive, e.bytes.data(), e.bytes.size(), 0);
        zip_int64_t index = zip_file_add(archive, e.name.c_str(), source, ZIP_FL_ENC_UTF_8);
        REQUIRE(index >= 0);
        zip_file_set_external_attributes(archive, static_cast<zip_uint64_t>(index), 0, ZIP_OPSYS_UNIX,
                                         static_cast<zip_uint32_t>(e.mode) << 16);
    }
    REQUIRE(zip_close(archive) == 0);
}

// Every file below `folder`, to see that nothing was written.
std::vector<std::string> listing(const fs::path& folder) {
    std::vector<std::string> out;
    for (auto& entry : fs::recursive_directory_iterator(folder)) out.push_back(entry.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

std::string refusal(const fs::path& file) {
    ArchiveReader::Opened opened = ArchiveReader::open(file);
    CHECK_FALSE(opened.archive);
    return opened.diagnostics.empty() ? std::string() : opened.diagnostics.front().message;
}

const std::string kDoc = mtlx("  <nodedef name=\"ND_x\" node=\"x\"><output name=\"out\" type=\"float\" /></nodedef>\n");

}  // namespace

TEST_CASE("archive: written from the same files, the same bytes, read back entry by entry") {
    TempTree tree;
    fs::path a = tree.write("in/a.mtlx", kDoc), b = tree.write("in/tex/b.png", std::string(5000, 'p'));
    REQUIRE_FALSE(writeArchive(tree / "one.zip", {{"a.mtlx", a}, {"tex/b.png", b}}));
    fs::last_write_time(a, fs::file_time_type::clock::now() - std::chrono::hours(50));
    REQUIRE_FALSE(writeArchive(tree / "two.zip", {{"a.mtlx", a}, {"tex/b.png", b}}));
    CHECK(readText(tree / "one.zip") == readText(tree / "two.zip"));
    ArchiveReader::Opened opened = ArchiveReader::open(tree / "one.zip");
    REQUIRE(opened.archive);
    CHECK(opened.archive->read("a.mtlx") == kDoc);
    CHECK(opened.archive->read("tex/b.png") == std::string(5000, 'p'));
    std::string why;
    CHECK_FALSE(opened.archive->read("absent", &why));
    CHECK(why == "'absent' is not in the archive");
    CHECK(isArchivePath("x.MTLZ"));
    CHECK_FALSE(isArchivePath("x.mtlx"));
}

TEST_CASE("archive: hostile archives are refused with a message") {
    TempTree tree;
    auto make = [&](const std::string& name, const std::vector<Entry>& entries) {
        fs::path file = tree / name;
        craft(file, entries);
        return file;
    };
    CHECK(refusal(make("slip.zip", {{"lib/ok.mtlx", kDoc}, {"lib/../../evil.mtlx", kDoc}})) ==
          "entry 'lib/../../evil.mtlx' leaves the archive with '..'");
    CHECK(refusal(make("absolute.zip", {{"/etc/evil.mtlx", kDoc}})) == "entry '/etc/evil.mtlx' has an absolute name");
    CHECK(refusal(make("drive.zip", {{"C:/evil.mtlx", kDoc}})).find("a drive letter") != std::string::npos);
    CHECK(refusal(make("backslash.zip", {{"..\\evil.mtlx", kDoc}})) == "entry '..\\evil.mtlx' holds a backslash");
    CHECK(refusal(make("symlink.zip", {{"lib/link.mtlx", "/etc/passwd", S_IFLNK | 0777}})) ==
          "entry 'lib/link.mtlx' is a symbolic link");
    CHECK(refusal(make("device.zip", {{"lib/fifo", "", S_IFIFO | 0644}})) == "entry 'lib/fifo' is not a regular file");
    // 64 MiB of zeros deflate to about 64 KiB: a thousandfold, far past any texture or document.
    std::string bomb = refusal(make("bomb.zip", {{"lib/big.mtlx", std::string(std::size_t(64) << 20, '\0')}}));
    CHECK(bomb.find("entry 'lib/big.mtlx' inflates") != std::string::npos);
    CHECK(bomb.find("(a zip bomb)") != std::string::npos);
    // Two entries of one name: libzip will not write them, so the second name is patched in the bytes.
    fs::path twice = make("twice.zip", {{"lib/a.mtlx", kDoc}, {"lib/b.mtlx", kDoc}});
    std::string bytes = readText(twice);
    for (std::size_t at; (at = bytes.find("lib/b.mtlx")) != std::string::npos;) bytes.replace(at, 10, "lib/a.mtlx");
    std::ofstream(twice, std::ios::binary | std::ios::trunc) << bytes;
    CHECK(refusal(twice) == "two of its entries have the same name");
    // The same name spelled twice ("lib/./c.mtlx", "lib/c.mtlx") gets past libzip, not past the reader.
    CHECK(refusal(make("spelled.zip", {{"lib/c.mtlx", kDoc}, {"lib/./c.mtlx", kDoc}})) == "entry 'lib/./c.mtlx' appears twice");
    tree.write("not-a-zip.zip", "just text");
    CHECK(refusal(tree / "not-a-zip.zip").rfind("not a readable zip archive", 0) == 0);
}

namespace {

// Rewrites the uncompressed size an entry's local and central headers declare (both, so that they agree,
// as libzip checks): a header may claim any size, whatever its data inflates to.
void declareSize(const fs::path& file, const std::string& name, std::uint32_t size) {
    std::string bytes = readText(file);
    auto put = [&](std::size_t at, std::uint32_t value) {
        for (int i = 0; i < 4; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<char>((value >> (8 * i)) & 0xff);
    };
    std::size_t patched = 0;
    for (std::size_t at = bytes.find(name); at != std::string::npos; at = bytes.find(name, at + 1)) {
        if (at >= 30 && bytes.compare(at - 30, 4, "PK\x03\x04") == 0) {
            put(at - 30 + 22, size);
            ++patched;
        } else if (at >= 46 && bytes.compare(at - 46, 4, "PK\x01\x02") == 0) {
            put(at - 46 + 24, size);
            ++patched;
        }
    }
    REQUIRE(patched == 2);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace

TEST_CASE("archive: an entry's declared size is held to the limits before any memory is taken for it") {
    TempTree tree;
    // 1.5 MiB that deflate cannot shrink, declared as 100 MiB: under the zip-bomb ratio, over a reader's
    // limit of 10 MiB. Refused from the header, not after reading (or allocating) 100 MiB.
    std::string noise(std::size_t(3) << 19, '\0');
    std::uint32_t state = 12345;
    for (char& c : noise) c = static_cast<char>((state = state * 1664525u + 1013904223u) >> 24);
    fs::path defs = tree.write("src/lib_defs.mtlx", noise);
    REQUIRE_FALSE(writeArchive(tree / "lib.zip", {{"lib/lib_defs.mtlx", defs}}));
    const std::uint32_t claimed = 100u << 20, limit = 10u << 20;
    declareSize(tree / "lib.zip", "lib/lib_defs.mtlx", claimed);
    ArchiveReader::Opened opened = ArchiveReader::open(tree / "lib.zip");
    INFO((opened.diagnostics.empty() ? std::string() : opened.diagnostics[0].message));
    REQUIRE(opened.archive);
    std::string why;
    CHECK_FALSE(opened.archive->read("lib/lib_defs.mtlx", &why, limit));
    CHECK(why == "'lib/lib_defs.mtlx' is 104857600 bytes, over the limit of 10485760");
    // Without a limit the memory follows the data, which ends long before the size claimed.
    CHECK_FALSE(opened.archive->read("lib/lib_defs.mtlx", &why));
    CHECK(why.rfind("'lib/lib_defs.mtlx' ", 0) == 0);

    LibraryOptions options;
    options.limits.maxFileBytes = limit;
    LibrarySet set(options);
    set.addRoot(tree / "lib.zip");
    REQUIRE(set.diagnostics().size() == 1);
    CHECK(set.diagnostics()[0].code == "io/too-large");
    CHECK(set.diagnostics()[0].message == "the file is 104857600 bytes, over mxkit's limit of 10485760");
}

TEST_CASE("archive: a refused archive loads no library, fails the package check, and writes nothing") {
    TempTree tree;
    craft(tree / "slip.zip", {{"lib/lib_defs.mtlx", kDoc}, {"../lib_defs.mtlx", kDoc}});
    craft(tree / "link.zip", {{"manifest.json", "{}"}, {"lib/lib_defs.mtlx", "x", S_IFLNK | 0777}});
    std::vector<std::string> before = listing(tree.root());
    for (const char* name : {"slip.zip", "link.zip"}) {
        CAPTURE(name);
        LibrarySet set;
        CHECK_FALSE(set.addRoot(tree / name));
        REQUIRE(set.diagnostics().size() == 1);
        CHECK(set.diagnostics()[0].code == "library/archive");
        CHECK(set.diagnostics()[0].message.rfind("library archive refused: entry '", 0) == 0);
        CHECK(set.diagnostics()[0].location.path() == (tree / name).string());
        CHECK(set.nodeDefs().empty());

        lint::LintOptions options;
        options.useConfig = false;
        lint::Linter linter(options);
        lint::FileLint result = linter.lintPackage(tree / name);
        REQUIRE(result.fatal);
        CHECK(result.fatal->message.find("cannot check package") != std::string::npos);
    }
    CHECK(listing(tree.root()) == before);
}

TEST_CASE("archive: a library archive's XIncludes are found inside it") {
    TempTree tree;
    fs::path defs = tree.write("src/lib/lib_defs.mtlx", mtlx("  <xi:include href=\"lib_ng.mtlx\" />\n"));
    fs::path ng = tree.write("src/lib/lib_ng.mtlx", kDoc);
    REQUIRE_FALSE(writeArchive(tree / "lib.zip", {{"lib/lib_defs.mtlx", defs}, {"lib/lib_ng.mtlx", ng}}));
    LibrarySet set;
    CHECK(set.addRoot(tree / "lib.zip"));
    CHECK(errorsOf(set.diagnostics()).empty());
    const NodeDef* nd = set.nodeDef("ND_x");
    REQUIRE(nd);
    const LibraryFile* file = set.fileOf(nd->element);
    REQUIRE(file);
    CHECK(file->path == (tree / "lib.zip").string() + "!/lib/lib_ng.mtlx");
    CHECK(file->includedAt.known());
}
