// A studio program linking the installed libmxkit through its facade (mxkit/mxkit.h): the embedded
// libraries it finds by itself must be the package's mxkit_LIBRARIES_DIR; with them a stdlib node lints
// clean and evaluates, a made-up node is spec/unknown-node. Prints what it found; exit 1 when anything is off.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "mxkit/mxkit.h"
#include "mxkit/version.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    std::printf("consumer linked mxkit %s, runs %s, reads MaterialX %s\n", MXKIT_VERSION, mxkit::version().c_str(),
                mxkit::materialxVersion().c_str());
    std::optional<fs::path> found = mxkit::librariesFolder();
    std::printf("libraries: %s (package: %s)\n", found ? found->c_str() : "none", CONSUMER_LIBRARIES_DIR);
    bool same = found && fs::equivalent(*found, CONSUMER_LIBRARIES_DIR);

    mxkit::Libraries libraries;
    for (const mxkit::Diagnostic& d : libraries.diagnostics()) std::printf("%s\n", mxkit::formatDiagnostic(d).c_str());

    fs::path work = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path();
    fs::path good = work / "good.mtlx";
    std::ofstream(good) << "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
                           "  <multiply name=\"m\" type=\"float\">\n"
                           "    <input name=\"in1\" type=\"float\" value=\"0.5\"/>\n"
                           "    <input name=\"in2\" type=\"float\" value=\"0.25\"/>\n"
                           "  </multiply>\n</materialx>\n";
    mxkit::LintReport clean = mxkit::lintFiles({good});
    mxkit::LintReport bad = mxkit::lintString("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
                                              "  <no_such_node name=\"n\" type=\"float\"/>\n</materialx>\n",
                                              work / "bad.mtlx");
    for (const mxkit::LintReport* report : {&clean, &bad}) {
        if (report->fatal) std::printf("fatal: %s\n", mxkit::formatDiagnostic(*report->fatal).c_str());
        for (const mxkit::LintFinding& f : report->findings) std::printf("%s\n", mxkit::formatDiagnostic(f.diagnostic).c_str());
    }
    std::printf("good: %zu error(s), bad: %zu error(s)\n", clean.errors(), bad.errors());

    mxkit::Evaluation value = mxkit::evaluate(good, "m", {}, libraries);
    for (const mxkit::Diagnostic& d : value.diagnostics) std::printf("%s\n", mxkit::formatDiagnostic(d).c_str());
    std::string text = value.ok && value.outputs.size() == 1 ? value.outputs[0].text : "nothing";
    std::printf("m = %s\n", text.c_str());
    bool ok = same && libraries.ok() && !clean.fatal && clean.errors() == 0 && !bad.fatal && bad.errors() > 0 &&
              value.ok && text == "0.125";
    return ok ? 0 : 1;
}
