// spec/unknown-colorspace with an OpenColorIO config in force ($OCIO, the config the evaluator converts
// with): its colour spaces, aliases and roles are known names; without it only MaterialX's are.

#include <doctest/doctest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "mxkit/image/image_io.h"
#include "mxkit/lint/linter.h"
#include "ocio_config.h"

using namespace mxkit;

namespace {

// The messages of the document's spec/unknown-colorspace findings, linted as a file of its own.
std::vector<std::string> unknownSpaces(const std::string& colorspace) {
    const std::string text = "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
                             "  <image name=\"tex\" type=\"color3\">\n"
                             "    <input name=\"file\" type=\"filename\" value=\"a.exr\" colorspace=\"" +
                             colorspace + "\" />\n  </image>\n</materialx>\n";
    lint::LintOptions options;
    options.useConfig = false;
    options.select = std::vector<std::string>{"spec/unknown-colorspace"};
    lint::Linter linter(options);
    lint::FileLint result = linter.lintText("doc.mtlx", text);
    REQUIRE_FALSE(result.fatal);
    std::vector<std::string> messages;
    for (const lint::Finding& f : result.findings) {
        CHECK(f.diagnostic.code == "spec/unknown-colorspace");
        CHECK(f.diagnostic.location.str() == "doc.mtlx:4:54");
        messages.push_back(f.diagnostic.message);
    }
    return messages;
}

}  // namespace

TEST_CASE("lint spec/unknown-colorspace: $OCIO's config names colour spaces too") {
    const char* was = std::getenv("OCIO");
    const std::string previous = was ? was : "";
    ::unsetenv("OCIO");
    // Without a config: MaterialX's names only.
    CHECK(unknownSpaces("srgb_texture").empty());
    CHECK(unknownSpaces("doubled").size() == 1);
    std::string why;
    if (!image::available(&why)) {
        MESSAGE("skipped the config half: " << why);
    } else {
        test_ocio::Config config;  // sets $OCIO for this scope: "lin", "doubled" (alias "twice"), roles naming "lin"
        CHECK(unknownSpaces("doubled").empty());
        CHECK(unknownSpaces("lin").empty());
        CHECK(unknownSpaces("twice").empty());         // an alias
        CHECK(unknownSpaces("scene_linear").empty());  // a role
        CHECK(unknownSpaces("srgb_texture").empty());  // MaterialX's names still count
        const std::vector<std::string> unknown = unknownSpaces("tripled");
        REQUIRE(unknown.size() == 1);
        CHECK(unknown[0].find("unknown colour space 'tripled' (in neither MaterialX's default spaces nor the "
                              "OpenColorIO config") != std::string::npos);
        CHECK(unknown[0].find("($OCIO)") != std::string::npos);
    }
    {
        // A $OCIO that is no config: the finding says so.
        ::setenv("OCIO", "/no/such/config.ocio", 1);
        const std::vector<std::string> unknown = unknownSpaces("doubled");
        REQUIRE(unknown.size() == 1);
        if (image::available()) CHECK(unknown[0].find("$OCIO's '/no/such/config.ocio' cannot be read") != std::string::npos);
    }
    if (was)
        ::setenv("OCIO", previous.c_str(), 1);
    else
        ::unsetenv("OCIO");
}
