// A program of a studio's own, linking libmxkit: lints a document, then evaluates one of its elements at
// a texture coordinate, with the standard libraries libmxkit finds by itself.
//
//   lint_and_eval FILE ELEMENT [U V]

#include <cstdio>
#include <cstdlib>
#include <string>

// One header per capability (mxkit/mxkit.h would include them all).
#include <mxkit/eval.h>
#include <mxkit/lint.h>

int main(int argc, char** argv) {
    if (argc != 3 && argc != 5) {
        std::fprintf(stderr, "usage: lint_and_eval FILE ELEMENT [U V]\n");
        return 2;
    }
    const std::string file = argv[1], element = argv[2];

    mxkit::Libraries libraries;  // the embedded standard libraries, found beside libmxkit
    for (const mxkit::Diagnostic& d : libraries.diagnostics()) std::fprintf(stderr, "%s\n", mxkit::formatDiagnostic(d).c_str());
    if (!libraries.ok()) return 2;

    mxkit::LintReport report = mxkit::lintFiles({file});
    if (report.fatal) {
        std::fprintf(stderr, "%s\n", mxkit::formatDiagnostic(*report.fatal).c_str());
        return 2;
    }
    for (const mxkit::LintFinding& f : report.findings) std::printf("%s\n", mxkit::formatDiagnostic(f.diagnostic).c_str());
    std::printf("lint: %zu errors, %zu warnings\n", report.errors(), report.warnings());

    mxkit::EvalSettings settings;
    if (argc == 5) settings.uv = {std::strtof(argv[3], nullptr), std::strtof(argv[4], nullptr)};
    mxkit::Evaluation value = mxkit::evaluate(file, element, settings, libraries);
    for (const mxkit::Diagnostic& d : value.diagnostics)
        if (d.severity != mxkit::Severity::Note) std::fprintf(stderr, "%s\n", mxkit::formatDiagnostic(d).c_str());
    if (!value.ok) return 1;
    for (const mxkit::OutputValue& out : value.outputs) std::printf("%s %s = %s\n", element.c_str(), out.name.c_str(), out.text.c_str());
    return 0;
}
