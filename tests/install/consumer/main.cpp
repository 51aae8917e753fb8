// Reads a document and lints two with only the libraries of mxkit_LIBRARIES_DIR: a stdlib node resolves
// (no finding), a made-up one is spec/unknown-node. Prints what it found; exit 1 when anything is off.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "mxkit/io/reader.h"
#include "mxkit/lint/linter.h"
#include "mxkit/version.h"

namespace fs = std::filesystem;

static int errorsAndPrint(mxkit::lint::Linter& linter, const fs::path& file, const char* text) {
    std::ofstream(file) << text;
    mxkit::lint::FileLint result = linter.lintFile(file);
    if (result.fatal) {
        std::printf("%s: fatal: %s\n", file.filename().c_str(), result.fatal->message.c_str());
        return -1;
    }
    int errors = 0;
    for (const mxkit::lint::Finding& f : result.findings) {
        std::printf("%s: %s\n", file.filename().c_str(), f.diagnostic.code.c_str());
        if (f.diagnostic.severity == mxkit::Severity::Error) errors++;
    }
    return errors;
}

int main(int argc, char** argv) {
    mxkit::ReadResult r = mxkit::readDocumentFromString("<materialx version=\"1.39\"/>", "inline.mtlx");
    if (!r.document) return 1;
    std::printf("consumer linked mxkit %s, read version %s\n", MXKIT_VERSION, std::string(r.document->version()).c_str());
    std::printf("libraries: %s\n", CONSUMER_LIBRARIES_DIR);

    fs::path work = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path();
    mxkit::lint::LintOptions options;
    options.useDefaultLibraries = false;  // only what the package says
    options.useConfig = false;
    options.libraries = {CONSUMER_LIBRARIES_DIR};
    mxkit::lint::Linter linter(options);
    int good = errorsAndPrint(linter, work / "good.mtlx",
                              "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
                              "  <add name=\"sum\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"1\"/></add>\n"
                              "</materialx>\n");
    int bad = errorsAndPrint(linter, work / "bad.mtlx",
                             "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
                             "  <no_such_node name=\"n\" type=\"float\"/>\n</materialx>\n");
    std::printf("good: %d error(s), bad: %d error(s)\n", good, bad);
    return good == 0 && bad > 0 ? 0 : 1;
}
