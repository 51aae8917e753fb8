// Every documented limit (docs/limits.md) is hit here, and each says what it is when hit.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <pthread.h>
#include <random>
#include <string>

#include "mxkit/eval/compiler.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/image/image_io.h"
#include "mxkit/io/reader.h"
#include "mxkit/library/library.h"
#include "mxkit/resolve/loader.h"

namespace fs = std::filesystem;
using namespace mxkit;

namespace {

struct LimitsDir {
    fs::path path;
    LimitsDir() {
        std::random_device rd;
        path = fs::temp_directory_path() / ("mxkit-limits-" + std::to_string(rd()));
        fs::create_directories(path);
    }
    ~LimitsDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    fs::path write(const std::string& name, const std::string& text) const {
        std::ofstream(path / name, std::ios::binary) << text;
        return path / name;
    }
};

const Diagnostic* findCode(const Diagnostics& diagnostics, std::string_view code) {
    for (const Diagnostic& d : diagnostics)
        if (d.code == code) return &d;
    return nullptr;
}

std::string nested(std::size_t depth) {
    std::string text = "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">";
    for (std::size_t i = 0; i < depth; ++i) text += "<nodegraph name=\"g\">";
    for (std::size_t i = 0; i < depth; ++i) text += "</nodegraph>";
    return text + "</materialx>\n";
}

// A chain of `length` add nodes, each adding 1 to the one before; the first reads texcoord so that nothing
// folds away.
std::string addChain(std::size_t length) {
    std::string text = "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
                       "<texcoord name=\"n0\" type=\"vector2\"/>\n<extract name=\"e\" type=\"float\"><input "
                       "name=\"in\" type=\"vector2\" nodename=\"n0\"/><input name=\"index\" type=\"integer\" "
                       "value=\"0\"/></extract>\n";
    std::string previous = "e";
    for (std::size_t i = 1; i <= length; ++i) {
        std::string name = "a" + std::to_string(i);
        text += "<add name=\"" + name + "\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"" + previous +
                "\"/><input name=\"in2\" type=\"float\" value=\"1\"/></add>\n";
        previous = name;
    }
    return text + "</materialx>\n";
}

const LibrarySet& embeddedLibraries() {
    static LibrarySet set = loadLibraries(LibraryRootOptions{});
    return set;
}

}  // namespace

TEST_CASE("limits: element depth (256 levels) stops reading with xml/too-deep at the element") {
    ReadResult ok = readDocumentFromString(nested(255), "deep.mtlx");
    CHECK(ok.document);
    ReadResult deep = readDocumentFromString(nested(100000), "deep.mtlx");
    CHECK_FALSE(deep.document);
    const Diagnostic* d = findCode(deep.diagnostics, "xml/too-deep");
    REQUIRE(d);
    CHECK(d->message.find("deeper than 256 levels") != std::string::npos);
    CHECK(d->location.line == 2);
    CHECK(d->location.column > 1);
}

TEST_CASE("limits: file size (1 GiB by default) gives io/too-large with the sizes") {
    ReadLimits limits;
    CHECK(limits.maxFileBytes == (std::size_t(1) << 30));
    limits.maxFileBytes = 100;
    std::string text = nested(10);
    REQUIRE(text.size() > 100);
    ReadResult fromString = readDocumentFromString(text, "big.mtlx", limits);
    const Diagnostic* d = findCode(fromString.diagnostics, "io/too-large");
    REQUIRE(d);
    CHECK(d->message == "the file is " + std::to_string(text.size()) + " bytes, over mxkit's limit of 100");
    LimitsDir dir;
    ReadResult fromFile = readDocumentFromFile(dir.write("big.mtlx", text), limits);
    CHECK_FALSE(fromFile.document);
    REQUIRE(findCode(fromFile.diagnostics, "io/too-large"));
    CHECK(*findCode(fromFile.diagnostics, "io/too-large")->location.file == (dir.path / "big.mtlx").string());
}

TEST_CASE("limits: XInclude depth (64 files) gives xinclude/too-deep at the include") {
    LimitsDir dir;
    const int files = 70;
    for (int i = 0; i < files; ++i) {
        std::string text = "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n";
        if (i + 1 < files) text += "  <xi:include href=\"f" + std::to_string(i + 1) + ".mtlx\"/>\n";
        text += "</materialx>\n";
        dir.write("f" + std::to_string(i) + ".mtlx", text);
    }
    LoadResult loaded = loadDocument(dir.path / "f0.mtlx", SearchPath{});
    const Diagnostic* d = findCode(loaded.diagnostics, "xinclude/too-deep");
    REQUIRE(d);
    CHECK(d->message == "XIncludes nest deeper than 64 files (mxkit's limit)");
    CHECK(d->location.line == 3);
    LoadOptions shallow;
    shallow.maxIncludeDepth = 3;
    LoadResult limited = loadDocument(dir.path / "f60.mtlx", SearchPath{}, shallow);
    REQUIRE(findCode(limited.diagnostics, "xinclude/too-deep"));
    CHECK(findCode(limited.diagnostics, "xinclude/too-deep")->message.find("deeper than 3 files") != std::string::npos);
}

TEST_CASE("limits: graph depth (2000 nodes) gives eval/too-deep - shorter chains compile") {
    const LibrarySet& libraries = embeddedLibraries();
    ReadResult ok = readDocumentFromString(addChain(1500), "chain.mtlx");
    REQUIRE(ok.document);
    eval::LibraryLookup okLookup(*ok.document, libraries);
    eval::CompileResult compiled = eval::compile(*ok.document, "a1500", "", okLookup);
    CHECK(compiled.program);

    ReadResult deep = readDocumentFromString(addChain(2100), "chain.mtlx");
    REQUIRE(deep.document);
    eval::LibraryLookup lookup(*deep.document, libraries);
    eval::CompileResult tooDeep = eval::compile(*deep.document, "a2100", "", lookup);
    CHECK_FALSE(tooDeep.program);
    const Diagnostic* d = findCode(tooDeep.diagnostics, "eval/too-deep");
    REQUIRE(d);
    CHECK(d->message == "the graph is deeper than 2000 nodes (mxkit's limit)");
    CHECK(*d->location.file == "chain.mtlx");
    CHECK(d->location.line > 2);
}

TEST_CASE("limits: the graph depth limit holds whatever the caller's stack") {
    // compile() runs on a stack of its own: a caller on a 256 KiB thread (smaller than the 2,000 levels
    // need) compiles the same graphs and meets the same limit.
    struct Job {
        std::string text;
        std::string element;
        bool compiled = false;
        std::string message;
        static void* run(void* self) {
            Job& job = *static_cast<Job*>(self);
            ReadResult read = readDocumentFromString(job.text, "chain.mtlx");
            if (!read.document) return nullptr;
            eval::LibraryLookup lookup(*read.document, embeddedLibraries());
            eval::CompileResult r = eval::compile(*read.document, job.element, "", lookup);
            job.compiled = r.program.has_value();
            if (const Diagnostic* d = findCode(r.diagnostics, "eval/too-deep")) job.message = d->message;
            return nullptr;
        }
    };
    embeddedLibraries();  // loaded here, on the big stack
    for (std::size_t length : {1500, 2100}) {
        Job job{addChain(length), "a" + std::to_string(length), false, {}};
        pthread_attr_t attributes;
        REQUIRE(pthread_attr_init(&attributes) == 0);
        REQUIRE(pthread_attr_setstacksize(&attributes, 256 * 1024) == 0);
        pthread_t thread;
        REQUIRE(pthread_create(&thread, &attributes, &Job::run, &job) == 0);
        pthread_join(thread, nullptr);
        pthread_attr_destroy(&attributes);
        INFO("chain of ", length);
        CHECK(job.compiled == (length == 1500));
        if (length == 2100) CHECK(job.message == "the graph is deeper than 2000 nodes (mxkit's limit)");
    }
}

TEST_CASE("limits: a graph deeper than the compiler's stack is an error, not a crash") {
    // With the node limit lifted, the stack check is what stops a 60,000-node chain.
    ReadResult read = readDocumentFromString(addChain(60000), "chain.mtlx");
    REQUIRE(read.document);
    eval::LibraryLookup lookup(*read.document, embeddedLibraries());
    eval::CompileOptions options;
    options.maxGraphDepth = 1000000;
    eval::CompileResult r = eval::compile(*read.document, "a60000", "", lookup, options);
    CHECK_FALSE(r.program);
    const Diagnostic* d = findCode(r.diagnostics, "eval/too-deep");
    REQUIRE(d);
    CHECK(d->message.find("the graph is too deep to compile: ") == 0);
    CHECK(d->message.find("fill the compiler's stack") != std::string::npos);
}

TEST_CASE("limits: instruction count (1,000,000 kernel calls) gives eval/too-large") {
    CHECK(eval::CompileOptions{}.maxInstructions == 1000000);
    ReadResult read = readDocumentFromString(addChain(50), "chain.mtlx");
    REQUIRE(read.document);
    eval::LibraryLookup lookup(*read.document, embeddedLibraries());
    eval::CompileOptions options;
    options.maxInstructions = 20;
    eval::CompileResult compiled = eval::compile(*read.document, "a50", "", lookup, options);
    CHECK_FALSE(compiled.program);
    const Diagnostic* d = findCode(compiled.diagnostics, "eval/too-large");
    REQUIRE(d);
    CHECK(d->message == "the graph compiles to more than 20 kernel calls (mxkit's limit)");
}

TEST_CASE("limits: image size, checked before pixel memory is taken") {
    using namespace mxkit::image;
    CHECK(checkImageSize(16384, 16384, 4).empty());
    CHECK(checkImageSize(0, 16, 4) == "the image size 0 x 16 (4 channels) has no pixels");
    CHECK(checkImageSize(-5, 16, 4).find("has no pixels") != std::string::npos);
    CHECK(checkImageSize(70000, 1, 4) == "the image is 70000 x 1, over mxkit's limit of 65536 texels a side");
    CHECK(checkImageSize(20000, 20000, 4) ==
          "the image is 20000 x 20000 (400000000 texels), over mxkit's limit of 268435456 texels");
    CHECK(checkImageSize(16384, 16384, 5).find("with 5 channels, over mxkit's limit of 1073741824 values") !=
          std::string::npos);
    if (!available()) return;  // the plugin's side needs OpenImageIO
    LimitsDir dir;
    // A binary PPM whose header claims 60000 x 60000 texels, with three bytes of pixels.
    fs::path huge = dir.write("huge.ppm", "P6\n60000 60000\n255\n\x01\x02\x03");
    image::ReadResult read = readImage(huge);
    CHECK_FALSE(read.image);
    CHECK(read.error == "the image is 60000 x 60000 (3600000000 texels), over mxkit's limit of 268435456 texels");
    std::string error;
    WriteSpec spec;
    spec.width = 100000;
    spec.height = 4;
    spec.channels = 3;
    CHECK_FALSE(openImageWriter(dir.path / "out.png", spec, error));
    CHECK(error == "the image is 100000 x 4, over mxkit's limit of 65536 texels a side");
    CHECK_FALSE(fs::exists(dir.path / "out.png"));
}
