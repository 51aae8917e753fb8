// The tools and the C++ API agree: the same file linted by mxlint (--format json) and by lintFiles gives the
// same findings; mxbake and bakeFile write the same pixels (the same bytes, but for an EXR's capture date); mxeval and evaluate give the same value; mxdiff
// and diffLibraries the same changes. Each side runs in its own process (the tools from the build tree).
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <unistd.h>
#include <vector>

#include "mxkit/bake.h"
#include "mxkit/diff.h"
#include "mxkit/eval.h"
#include "mxkit/image/image_io.h"
#include "mxkit/lint.h"

namespace fs = std::filesystem;

namespace {

const fs::path kData = MXKIT_TEST_DATA;
const fs::path kTools = MXKIT_TOOLS_DIR;

std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// Runs a tool with `args`, its standard output into `out` and its errors into `err`; the exit code.
int run(const std::string& tool, const std::vector<std::string>& args, const fs::path& out, const fs::path& err = "/dev/null") {
    std::string command = quoted((kTools / tool).string());
    for (const std::string& a : args) command += " " + quoted(a);
    command += " </dev/null >" + quoted(out.string()) + " 2>" + quoted(err.string());
    int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string contents(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

fs::path scratchFolder(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / ("mxkit-test-agree-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// A finding as both sides can spell it: rule, severity (mxlint's JSON calls notes "info"), file, line,
// column, message, element.
using Finding = std::tuple<std::string, std::string, std::string, int, int, std::string, std::string>;

std::string canonical(const std::string& file) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(file), ec);
    return ec ? file : p.string();
}

}  // namespace

TEST_CASE("lintFiles gives the findings mxlint --format json gives, for files and folders") {
    fs::path dir = scratchFolder("lint");
    const std::vector<fs::path> inputs = {kData / "lint" / "naming", kData / "lint" / "spec" / "multioutput.mtlx",
                                          kData / "lint" / "xml"};
    std::vector<std::string> args = {"--format", "json"};
    for (const fs::path& p : inputs) args.push_back(p.string());
    const int rc = run("mxlint", args, dir / "report.json");
    REQUIRE((rc == 0 || rc == 1));
    nlohmann::json report = nlohmann::json::parse(contents(dir / "report.json"));
    std::vector<Finding> fromTool;
    for (const nlohmann::json& d : report.at("diagnostics"))
        fromTool.emplace_back(d.at("rule"), d.at("severity"), canonical(d.at("file")), d.at("line"), d.at("column"),
                              d.at("message"), d.at("element"));

    mxkit::LintReport linted = mxkit::lintFiles(inputs);
    REQUIRE_FALSE(linted.fatal);
    std::vector<Finding> fromApi;
    for (const mxkit::LintFinding& f : linted.findings) {
        const mxkit::Diagnostic& d = f.diagnostic;
        std::string severity = d.severity == mxkit::Severity::Note ? "info" : mxkit::severityName(d.severity);
        fromApi.emplace_back(d.code, severity, canonical(d.location.path()), d.location.line, d.location.column, d.message,
                             f.element);
    }
    // Enough findings of enough kinds that an agreement means something.
    CHECK(fromTool.size() >= 10);
    CHECK(fromApi == fromTool);
    CHECK(rc == (linted.errors() > 0 ? 1 : 0));
    fs::remove_all(dir);
}

TEST_CASE("bakeFile writes the pixels mxbake writes, for one output and for a material") {
    mxkit::Libraries libraries;
    REQUIRE(libraries.ok());
    fs::path dir = scratchFolder("bake");
    const fs::path graph = kData / "eval" / "graph.mtlx";

    // One output with options of every kind: size, format, depth, samples, geometry.
    REQUIRE(run("mxbake", {graph.string(), "g/out", "-o", (dir / "tool.exr").string(), "--size", "12x8", "--depth", "float",
                           "--samples", "2", "--geometry", "uv", "-q"},
                dir / "stdout") == 0);
    mxkit::BakeSettings settings;
    settings.element = "g/out";
    settings.width = 12;
    settings.height = 8;
    settings.depth = "float";
    settings.samples = 2;
    settings.geometry = mxkit::Geometry::Plane;
    mxkit::Baking baked = mxkit::bakeFile(graph, dir / "api.exr", settings, libraries);
    REQUIRE(baked.ok);
    // OpenEXR files carry the time they were written (capDate): the pixels and their layout are compared.
    mxkit::image::ReadResult tool = mxkit::image::readImage(dir / "tool.exr"), api = mxkit::image::readImage(dir / "api.exr");
    REQUIRE(tool.image);
    REQUIRE(api.image);
    CHECK(tool.image->width == 12);
    CHECK(tool.image->height == 8);
    CHECK(tool.image->bitsPerChannel == 32);
    CHECK(tool.image->channels == api.image->channels);
    CHECK(tool.image->bitsPerChannel == api.image->bitsPerChannel);
    CHECK(tool.image->pixels == api.image->pixels);
    CHECK(contents(dir / "tool.exr").size() == contents(dir / "api.exr").size());

    // Every material of a document: the same images (PNG, without a date) and the same baked document, byte for byte.
    const fs::path marble = kData.parent_path().parent_path() / "examples" / "materials" / "marble.mtlx";
    REQUIRE(run("mxbake", {marble.string(), "-o", (dir / "tool").string(), "--resolution", "8", "-q"}, dir / "stdout") == 0);
    mxkit::BakeSettings materials;
    materials.width = materials.height = 8;
    REQUIRE(mxkit::bakeFile(marble, dir / "api", materials, libraries).ok);
    std::map<std::string, std::string> toolFiles, apiFiles;
    for (const fs::directory_entry& e : fs::directory_iterator(dir / "tool")) toolFiles[e.path().filename().string()] = contents(e.path());
    for (const fs::directory_entry& e : fs::directory_iterator(dir / "api")) apiFiles[e.path().filename().string()] = contents(e.path());
    CHECK(toolFiles.size() >= 2);
    CHECK(toolFiles == apiFiles);

    // The same refusal: mxbake's error is the API's diagnostic (here the baker's: the depth is checked against
    // the format that the output's extension gives).
    REQUIRE(run("mxbake", {graph.string(), "g/out", "-o", (dir / "bad.jpg").string(), "--depth", "16"}, dir / "stdout",
                dir / "stderr") == 2);
    settings = {};
    settings.element = "g/out";
    settings.depth = "16";
    baked = mxkit::bakeFile(graph, dir / "bad.jpg", settings, libraries);
    REQUIRE(baked.diagnostics.size() == 1);
    CHECK(contents(dir / "stderr").find("error: " + baked.diagnostics[0].message + " [" + baked.diagnostics[0].code + "]") !=
          std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("evaluate gives the value mxeval --json gives") {
    mxkit::Libraries libraries;
    fs::path dir = scratchFolder("eval");
    const fs::path graph = kData / "eval" / "graph.mtlx";
    REQUIRE(run("mxeval", {graph.string(), "g/out", "--uv", "0.3,0.6", "--geometry", "quad", "--resolution", "64", "--json"},
                dir / "value.json") == 0);
    nlohmann::json value = nlohmann::json::parse(contents(dir / "value.json"));
    mxkit::EvalSettings settings;
    settings.uv = {0.3f, 0.6f};
    settings.geometry = mxkit::Geometry::BakeQuad;
    settings.resolution = {64, 64};
    settings.footprint = true;  // mxeval --resolution: a texel of the bake
    mxkit::Evaluation e = mxkit::evaluate(graph, "g/out", settings, libraries);
    REQUIRE(e.ok);
    REQUIRE(e.outputs.size() == 1);
    CHECK(value.at("type") == e.outputs[0].type);
    CHECK(value.at("value").get<std::vector<float>>() == e.outputs[0].components);
    fs::remove_all(dir);
}

TEST_CASE("diffLibraries gives the changes mxdiff --format json gives") {
    fs::path dir = scratchFolder("diff");
    const fs::path oldFile = kData / "diff" / "kinds" / "old.mtlx", newFile = kData / "diff" / "kinds" / "new.mtlx";
    REQUIRE(run("mxdiff", {oldFile.string(), newFile.string(), "--format", "json", "--no-look"}, dir / "report.json") == 1);
    nlohmann::json report = nlohmann::json::parse(contents(dir / "report.json"));
    mxkit::DiffSettings settings;
    settings.looks = false;
    mxkit::LibraryDiff d = mxkit::diffLibraries(oldFile, newFile, settings);
    REQUIRE(d.ok);
    std::vector<std::pair<std::string, std::string>> fromTool, fromApi;
    for (const nlohmann::json& c : report.at("changes")) fromTool.emplace_back(c.at("kind"), c.at("element"));
    for (const mxkit::LibraryChange& c : d.changes) fromApi.emplace_back(c.kind, c.element);
    CHECK(fromTool.size() >= 5);
    CHECK(fromApi == fromTool);
    fs::remove_all(dir);
}
