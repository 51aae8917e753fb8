#include "common/cli.h"

#include <charconv>
#include <cstdlib>
#include <fmt/core.h>
#include <unistd.h>

#include "mxkit/library/default_libraries.h"
#include "mxkit/version.h"

namespace mxkit::cli {

std::string versionText(const std::string& tool) {
    return fmt::format("{} {} (mxkit, MaterialX {})", tool, MXKIT_VERSION, kMaterialXVersion);
}

bool librariesFound(const std::string& tool, bool useDefaultLibraries) {
    if (!useDefaultLibraries) return true;
    LibraryRootSearch search = findEmbeddedLibraryRoot();
    if (search.root) return true;
    fmt::print(stderr, "{}: error: {}\n", tool, librariesNotFoundMessage(search));
    return false;
}

bool useColor(std::FILE* stream, bool disabledByFlag) {
    if (disabledByFlag) return false;
    if (const char* no = std::getenv("NO_COLOR"); no && *no) return false;
    return ::isatty(::fileno(stream)) == 1;
}

void printDiagnostic(std::FILE* stream, const Diagnostic& diagnostic, bool color) {
    if (!color) {
        fmt::print(stream, "{}\n", formatDiagnostic(diagnostic));
        return;
    }
    const char* tint = diagnostic.severity == Severity::Error     ? "\x1b[1;31m"
                       : diagnostic.severity == Severity::Warning ? "\x1b[1;35m"
                                                                  : "\x1b[1;36m";
    std::string where = diagnostic.location.str();
    if (!where.empty()) fmt::print(stream, "\x1b[1m{}:\x1b[0m ", where);
    fmt::print(stream, "{}{}:\x1b[0m {}", tint, severityName(diagnostic.severity), diagnostic.message);
    if (!diagnostic.code.empty()) fmt::print(stream, " \x1b[2m[{}]\x1b[0m", diagnostic.code);
    fmt::print(stream, "\n");
    for (const Diagnostic::Related& r : diagnostic.related) {
        std::string at = r.location.str();
        fmt::print(stream, "  {}{}\x1b[1;36mnote:\x1b[0m {}\n", at, at.empty() ? "" : ": ", r.message);
    }
}

void addVersionFlag(CLI::App& app, const std::string& tool) {
    app.set_version_flag("--version", versionText(tool));
}

int parse(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        fmt::print(stderr, "{}: error: {}\nRun '{} --help' for usage.\n", app.get_name(), e.what(), app.get_name());
        return kExitUsage;
    }
    return -1;
}

bool parseInt(const std::string& text, int& out) {
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size();
}

bool parseImageSize(const std::string& text, int& width, int& height) {
    std::size_t x = text.find_first_of("xX");
    int w = 0, h = 0;
    if (x == std::string::npos || !parseInt(text.substr(0, x), w) || !parseInt(text.substr(x + 1), h) || w <= 0 || h <= 0)
        return false;
    width = w;
    height = h;
    return true;
}

void addTransformOptions(CLI::App& app, std::string& text, std::string& file) {
    app.add_option("--transform", text, "Place the object in the world for world-space nodes: 16 numbers, a MaterialX "
                                        "matrix44 row by row (translation in 13-15; a glTF node's matrix)")
        ->type_name("M");
    app.add_option("--transform-file", file, "Read the --transform matrix from a file")->type_name("FILE");
}

bool transformFromOptions(const std::string& tool, const std::string& text, const std::string& file,
                          eval::SpaceTransformResult& transform) {
    if (text.empty() && file.empty()) return true;
    if (!text.empty() && !file.empty()) {
        fmt::print(stderr, "{}: error: give --transform or --transform-file, not both\n", tool);
        return false;
    }
    eval::SpaceTransformResult r = file.empty() ? eval::parseSpaceTransform(text) : eval::readSpaceTransform(file);
    if (!r.transform) {
        fmt::print(stderr, "{}: error: {}: {}\n", tool, file.empty() ? "--transform" : "--transform-file", r.error);
        return false;
    }
    transform = r;
    return true;
}

}  // namespace mxkit::cli
