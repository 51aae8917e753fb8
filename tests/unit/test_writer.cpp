// Writing documents (io/writer.h): an element with no category has no XML form, so nothing is written.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "mxkit/io/reader.h"
#include "mxkit/io/writer.h"

using namespace mxkit;
namespace fs = std::filesystem;

namespace {

Document read(const std::string& text) {
    ReadResult r = readDocumentFromString(text, "w.mtlx");
    REQUIRE(r.document);
    return std::move(*r.document);
}

std::string contents(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST_CASE("writer: an element with an empty category is an error, and no file is written over") {
    const std::string text = "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <standard_surface name=\"ss\" type=\"surfaceshader\"/>\n</materialx>\n";
    Document document = read(text);
    CHECK_FALSE(writeDocumentToString(document).error);
    Element* shader = document.root.findChild("ss");
    REQUIRE(shader);
    shader->category.clear();

    DocumentText written = writeDocumentToString(document);
    REQUIRE(written.error);
    CHECK(written.text.empty());
    CHECK(written.error->code == "io/write");
    CHECK(written.error->message.find("'ss' has no category") != std::string::npos);
    CHECK(written.error->location.line == 3);

    fs::path dir = fs::temp_directory_path() / ("mxkit_writer_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fs::path file = dir / "user.mtlx";
    std::ofstream(file) << text;
    std::optional<Diagnostic> failed = writeDocumentToFile(document, file);
    CHECK(failed);
    CHECK(contents(file) == text);
    std::size_t entries = 0;
    for (auto it = fs::directory_iterator(dir); it != fs::directory_iterator(); ++it) ++entries;
    CHECK(entries == 1);  // no temporary file left beside it
    fs::remove_all(dir);
}
