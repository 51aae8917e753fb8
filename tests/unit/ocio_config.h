#pragma once
// A small OpenColorIO config written by a test, and $OCIO pointing at it while the test runs: "lin" is
// the reference space, "doubled" (alias "twice") holds half the reference's values (its to_reference
// doubles them), and the roles name "lin". The previous $OCIO comes back, and the file goes, at the end.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace test_ocio {

struct Config {
    std::filesystem::path folder, file;
    std::string previous;
    bool hadPrevious = false;

    Config() {
        static int counter = 0;
        folder = std::filesystem::temp_directory_path() /
                 ("mxkit_ocio_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        std::filesystem::create_directories(folder);
        file = folder / "config.ocio";
        std::ofstream out(file);
        out << "ocio_profile_version: 1\n"
               "roles:\n  default: lin\n  scene_linear: lin\n"
               "displays:\n  screen:\n    - !<View> {name: raw, colorspace: lin}\n"
               "colorspaces:\n"
               "  - !<ColorSpace>\n    name: lin\n    family: test\n"
               "  - !<ColorSpace>\n    name: doubled\n    family: test\n    aliases: [twice]\n"
               "    to_reference: !<MatrixTransform> {matrix: [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]}\n";
        if (const char* was = std::getenv("OCIO")) {
            previous = was;
            hadPrevious = true;
        }
        ::setenv("OCIO", file.c_str(), 1);
    }
    ~Config() {
        if (hadPrevious)
            ::setenv("OCIO", previous.c_str(), 1);
        else
            ::unsetenv("OCIO");
        std::error_code ec;
        std::filesystem::remove_all(folder, ec);
    }
    Config(const Config&) = delete;
    Config& operator=(const Config&) = delete;
};

}  // namespace test_ocio
