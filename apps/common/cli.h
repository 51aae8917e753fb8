#pragma once
// What every mxkit tool shares on its command line: exit codes, colour, version text, diagnostics output.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>
#include <string>

#include "mxkit/eval/transform.h"
#include "mxkit/model/diagnostic.h"

namespace mxkit::cli {

// Exit codes of every tool (docs/exit-codes.md).
enum ExitCode : int {
    kExitOk = 0,        // done, nothing at error level
    kExitFindings = 1,  // done, and something is wrong with the input (findings, failed bakes)
    kExitUsage = 2,     // could not run: bad flag, unreadable path, bad configuration
};

// "mxlint 0.1.0 (mxkit, MaterialX 1.39)"
// Called first in every tool's main: asks for large pages for the heap the run builds its models in
// (heap.cpp says why). Harmless where the system does not offer them.
void prepareHeap();

std::string versionText(const std::string& tool);

// Colour on a terminal unless NO_COLOR is set (https://no-color.org) or --no-color was given.
bool useColor(std::FILE* stream, bool disabledByFlag);

// Prints one diagnostic in the shared text format, with the severity coloured when `color`.
void printDiagnostic(std::FILE* stream, const Diagnostic& diagnostic, bool color);

// Adds --version to an app (CLI11 2.1 has set_version_flag, printing the text and exiting 0).
void addVersionFlag(CLI::App& app, const std::string& tool);

// Runs CLI11 parsing; on a usage error prints it with a hint and returns kExitUsage, on --help/--version
// prints and returns kExitOk; returns -1 when the tool should go on.
int parse(CLI::App& app, int argc, char** argv);

// With `useDefaultLibraries` (no --no-default-libraries), true when the embedded libraries are found; else
// prints "TOOL: error: libraries not found: <where it looked>" and gives false, and the tool exits
// kExitUsage rather than report every node as unknown.
bool librariesFound(const std::string& tool, bool useDefaultLibraries);

// A whole decimal number and nothing else ("8", "-1"; not "8x", " 8" or ""), for flags such as --threads.
bool parseInt(const std::string& text, int& out);

// "WxH" (or "WXH") with two positive whole numbers, for --size; the outputs are untouched when it fails.
bool parseImageSize(const std::string& text, int& width, int& height);

// --transform M and --transform-file FILE, the object's placement in the world (eval/transform.h), for the
// tools that evaluate (mxbake, mxeval).
void addTransformOptions(CLI::App& app, std::string& text, std::string& file);

// The placement those flags give, none when neither was given; a malformed, non-finite or singular matrix,
// an unreadable file or both flags at once prints "TOOL: error: ..." and gives false (exit kExitUsage).
bool transformFromOptions(const std::string& tool, const std::string& text, const std::string& file,
                          eval::SpaceTransformResult& transform);

}  // namespace mxkit::cli
