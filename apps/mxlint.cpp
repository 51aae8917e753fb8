// mxlint: validate and lint MaterialX documents and node libraries (docs/lint.md).

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <vector>
#include <fmt/core.h>
#include <unistd.h>

#include "common/cli.h"
#include "mxkit/io/writer.h"
#include "mxkit/library/default_libraries.h"
#include "mxkit/lint/baseline.h"
#include "mxkit/lint/fix.h"
#include "mxkit/lint/linter.h"
#include "mxkit/lint/package.h"
#include "mxkit/lint/project.h"
#include "mxkit/lint/report.h"
#include "mxkit/lsp/server.h"

namespace fs = std::filesystem;
using namespace mxkit;
using namespace mxkit::lint;

namespace {

int usageError(const std::string& message) {
    fmt::print(stderr, "mxlint: error: {}\nRun 'mxlint --help' for usage.\n", message);
    return cli::kExitUsage;
}

int couldNotRun(const Diagnostic& d) {
    std::string where = d.location.str();
    fmt::print(stderr, "{}{}error: {}\n", where, where.empty() ? "" : ": ", d.message);
    return cli::kExitUsage;
}

std::vector<std::string> splitRules(const std::vector<std::string>& lists) {
    std::vector<std::string> rules;
    for (const std::string& list : lists) {
        std::size_t start = 0;
        while (start <= list.size()) {
            std::size_t comma = list.find(',', start);
            std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            item.erase(0, item.find_first_not_of(" \t"));
            item.erase(item.find_last_not_of(" \t") + 1);
            if (!item.empty()) rules.push_back(item);
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
    }
    return rules;
}

// Writes to -o FILE atomically, or to stdout.
bool emit(const std::string& outputFile, const std::string& text) {
    if (outputFile.empty()) {
        fmt::print("{}", text);
        std::fflush(stdout);
        return true;
    }
    if (auto error = writeFileAtomically(outputFile, text)) {
        fmt::print(stderr, "mxlint: error: {}\n", error->message);
        return false;
    }
    return true;
}

std::string listRules(const std::string& format, const std::optional<std::vector<std::string>>& select) {
    auto selected = [&](const Rule* r) {
        return !select || std::any_of(select->begin(), select->end(), [&](const std::string& p) { return ruleMatches(p, r->id); });
    };
    std::string out;
    if (format == "markdown") {
        if (!select) return rulesIndexMarkdown();
        for (const std::string& family : ruleFamilies())
            if (std::any_of(allRules().begin(), allRules().end(), [&](const Rule* r) { return r->family() == family && selected(r); }))
                out += rulesMarkdown(family);
        return out;
    }
    for (const Rule* r : allRules())
        if (selected(r)) out += fmt::format("{:<36} {:<8} {}\n", r->id, severityWord(r->severity), r->summary);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    mxkit::cli::prepareHeap();
    CLI::App app{"Lint MaterialX documents and node libraries: XML and XInclude problems, what MaterialX's\n"
                 "validator checks (spec/ rules) and more, each finding with file:line:col and a rule id.\n"
                 "A file inside a library folder (one holding a *_defs.mtlx) is checked with its library's\n"
                 "definitions. Configuration: .mxlint.json, found by walking up from each path (docs/lint.md).\n\n"
                 "Exit codes: 0 no error-level findings, 1 error-level findings, 2 could not run.",
                 "mxlint"};
    std::vector<std::string> inputs, paths, libraries, selectLists, ignoreLists, targets, excludes;
    std::string format = "text", outputFile, configFile, explain, baselineFile, writeBaselineFile, threadsText = "0";
    bool quiet = false, verbose = false, noColor = false, noDefaultLibraries = false, printSearchPath = false;
    bool statistics = false, noConfig = false, listRulesFlag = false, warningsAsErrors = false, fix = false, diff = false;
    bool noIgnore = false, lsp = false;
    app.add_option("PATH", inputs, "Files and folders to lint (folders are searched recursively for *.mtlx)");
    app.add_option("--format", format, "Report format: text, json, sarif, github, gitlab (Code Quality), junit "
                                       "(markdown: with --list-rules)")
        ->check(CLI::IsMember({"text", "json", "sarif", "github", "gitlab", "junit", "markdown"}));
    app.add_option("-o,--output", outputFile, "Write the report to FILE (atomically) instead of stdout")->type_name("FILE");
    app.add_flag("--statistics", statistics, "Print the number of findings per rule instead of the findings (text)");
    app.add_option("--select", selectLists, "Only these rules: comma-separated ids or families (e.g. spec,xml/syntax)")
        ->type_name("RULES")->allow_extra_args(false);
    app.add_option("--ignore", ignoreLists, "Skip these rules: comma-separated ids or families")->type_name("RULES")->allow_extra_args(false);
    app.add_option("--exclude", excludes, "Do not lint paths matching GLOB, relative to the project root; without '/' it "
                                          "matches any file or folder name (repeatable)")
        ->type_name("GLOB")->allow_extra_args(false);
    app.add_flag("--no-ignore", noIgnore, "Also lint, in the folders given, hidden entries and what git ignores");
    app.add_option("--config", configFile, "Use this configuration file for every path (no .mxlint.json search)")->type_name("FILE");
    app.add_flag("--no-config", noConfig, "Use no configuration file");
    app.add_option("--target", targets, "A shading target the library is meant for (repeatable)")->type_name("T")->allow_extra_args(false);
    app.add_option("--path", paths, "Add a search-path directory (repeatable; searched first)")->type_name("DIR")->allow_extra_args(false);
    app.add_option("--library", libraries, "Add a library root folder (repeatable)")->type_name("DIR")->allow_extra_args(false);
    app.add_flag("--no-default-libraries", noDefaultLibraries, "Do not use mxkit's embedded libraries");
    app.add_flag("--print-search-path", printSearchPath, "Print the effective search path, in order, and exit");
    app.add_flag("--list-rules", listRulesFlag, "List the rules (with --select: those rules) and exit");
    app.add_option("--explain", explain, "Explain a rule: what, why, example, fix")->type_name("RULE");
    app.add_option("--baseline", baselineFile, "Hide the findings recorded in FILE (see --write-baseline)")->type_name("FILE");
    app.add_option("--write-baseline", writeBaselineFile, "Record the current findings in FILE and exit 0")->type_name("FILE");
    app.add_flag("--fix", fix, "Apply the safe fixes in place (renames of misnamed definitions, with their references; a legacy document rewritten as 1.39), then report what remains");
    app.add_flag("--diff", diff, "Print what --fix would change, as a unified diff, and write nothing (exit 1 when there is a change)");
    app.add_flag("--lsp", lsp, "Serve the Language Server Protocol on stdin/stdout for an editor: diagnostics as you type, "
                               "quick fixes, hover, go to definition (docs/editors.md); the lint flags (--select, --config, --library, ...) apply");
    app.add_flag("--warnings-as-errors", warningsAsErrors, "Treat warning-level findings as errors");
    app.add_option("--threads", threadsText, "Lint N files at once (default 0: one per core); the report is the same")->type_name("N");
    app.add_flag("-q,--quiet", quiet, "Print nothing but error-level findings");
    app.add_flag("-v,--verbose", verbose, "Also print each file read");
    app.add_flag("--no-color", noColor, "Never colour the output (NO_COLOR in the environment does the same)");
    cli::addVersionFlag(app, "mxlint");
    if (int rc = cli::parse(app, argc, argv); rc >= 0) return rc;

    std::vector<std::string> selected = splitRules(selectLists), ignored = splitRules(ignoreLists);
    for (const std::string& rule : selected)
        if (!patternKnown(rule)) return usageError(fmt::format("--select: '{}' names no rule or family (see --list-rules)", rule));
    for (const std::string& rule : ignored)
        if (!patternKnown(rule)) return usageError(fmt::format("--ignore: '{}' names no rule or family (see --list-rules)", rule));
    if (format == "markdown" && !listRulesFlag) return usageError("--format markdown is only for --list-rules");
    if (noConfig && !configFile.empty()) return usageError("--config and --no-config contradict each other");
    if (fix && !writeBaselineFile.empty()) return usageError("--fix and --write-baseline contradict each other");
    if (diff && !writeBaselineFile.empty()) return usageError("--diff and --write-baseline contradict each other");
    for (const std::string& glob : excludes)
        if (glob.empty() || glob[0] == '/')
            return usageError(fmt::format("--exclude '{}': a glob is relative to the project root", glob));
    int threads = 0;
    if (!cli::parseInt(threadsText, threads) || threads < 0)
        return usageError(fmt::format("--threads '{}' is not a whole number >= 0", threadsText));
    std::optional<std::vector<std::string>> select;
    if (!selectLists.empty()) select = selected;

    if (!explain.empty()) {
        const Rule* rule = findRule(explain);
        if (!rule) return usageError(fmt::format("--explain: no rule '{}' (see --list-rules)", explain));
        return emit(outputFile, explainRule(*rule)) ? cli::kExitOk : cli::kExitUsage;
    }
    if (listRulesFlag) {
        if (format != "text" && format != "markdown") return usageError("--list-rules prints text or markdown");
        return emit(outputFile, listRules(format, select)) ? cli::kExitOk : cli::kExitUsage;
    }

    LintOptions options;
    for (const std::string& p : paths) options.paths.emplace_back(p);
    for (const std::string& l : libraries) {
        std::error_code ec;
        if (!isLibraryRoot(l)) return usageError(fmt::format("--library: '{}' is not a folder or an archive", l));
        options.libraries.emplace_back(l);
    }
    options.useDefaultLibraries = !noDefaultLibraries;
    options.select = select;
    options.ignore = ignored;
    options.targets = targets;
    options.useConfig = !noConfig;
    options.warningsAsErrors = warningsAsErrors;
    if (!configFile.empty()) {
        ConfigResult config = readConfig(configFile);
        if (config.error) return couldNotRun(*config.error);
        options.configFile = fs::absolute(configFile);
    }

    if (printSearchPath) {
        SearchPath searchPath;
        for (const std::string& p : paths) searchPath.addPath(p);
        searchPath.addEnvironmentFromProcess();
        for (const std::string& l : libraries) searchPath.addLibraryRoot(l);
        if (!noDefaultLibraries)
            if (auto root = embeddedLibraryRoot()) searchPath.addLibraryRoot(*root);
        fmt::print("(the directory of the referencing document)\n");
        for (const SearchPathEntry& e : searchPath.entries()) fmt::print("{}\t{}\n", e.directory.string(), e.origin);
        return cli::kExitOk;
    }
    if (lsp) {
        if (!inputs.empty()) return usageError("--lsp takes no PATH: the editor sends the documents");
        if (!cli::librariesFound("mxlint", !noDefaultLibraries)) return cli::kExitUsage;
        return lsp::runLanguageServer({options, excludes});
    }
    if (inputs.empty()) return usageError("no PATH given");
    if (!cli::librariesFound("mxlint", !noDefaultLibraries)) return cli::kExitUsage;

    std::optional<Baseline> baseline;
    if (!baselineFile.empty()) {
        BaselineResult read = readBaseline(baselineFile);
        if (read.error) return couldNotRun(*read.error);
        baseline = std::move(read.baseline);
    }

    // The linter is deliberately never destroyed: the library sets it caches are read once per process,
    // and freeing their thousands of elements at exit would only cost time. It is held from a static
    // pointer, itself never destroyed, so that it stays reachable (a leak checker sees it kept, not lost).
    static auto* keptLinters = new std::vector<std::unique_ptr<Linter>>();
    keptLinters->push_back(std::make_unique<Linter>(options));
    const ProjectRoot root = findProjectRoot(options.configFile, options.useConfig);
    if (verbose) fmt::print(stderr, "mxlint: project root {} (from the {})\n", root.folder.string(), root.origin);
    ProjectPaths projectPaths(root.folder);

    // Gather the files first: a path that does not exist or cannot be read, a bad configuration, is a
    // usage error, reported before any output. Package folders (holding manifest.json) are recognised on
    // the way; each gets one package pass.
    CollectOptions collect;
    collect.exclude = excludes;
    collect.respectIgnores = !noIgnore;
    collect.root = root.folder;
    if (options.useConfig) collect.configFor = [linter = keptLinters->back().get()](const fs::path& p) { return linter->configFor(p); };
    Collected collected = collectFiles(inputs, collect);
    for (const std::string& note : collected.notes) fmt::print(stderr, "mxlint: note: {}\n", note);
    for (const fs::path& folder : collected.unseen) fmt::print(stderr, "mxlint: note: cannot read folder '{}': not linted\n", folder.string());
    if (collected.error) {
        if (collected.error->code == "lint/input") {
            fmt::print(stderr, "mxlint: error: {}\n", collected.error->message);
            return cli::kExitUsage;
        }
        return couldNotRun(*collected.error);
    }
    const std::vector<fs::path>& files = collected.files;
    const std::vector<fs::path>& packages = collected.packages;

    LintReport report;
    report.root = root.folder;
    bool progress = !quiet && files.size() > 1 && ::isatty(::fileno(stderr)) == 1;
    std::optional<Diagnostic> fatal;
    bool firstRun = true;
    auto lintAll = [&]() {
        if (!firstRun) keptLinters->push_back(std::make_unique<Linter>(options));
        firstRun = false;
        Linter& linter = *keptLinters->back();
        report = {};
        report.root = root.folder;
        std::function<void(std::size_t, const fs::path&)> showProgress;
        if (progress)
            showProgress = [&](std::size_t done, const fs::path& file) {
                fmt::print(stderr, "\r\x1b[K[{}/{}] {}", done, files.size(), file.string());
            };
        std::vector<FileLint> results = linter.lintFiles(files, static_cast<unsigned>(threads), showProgress);
        if (progress) fmt::print(stderr, "\r\x1b[K");
        // In the order given, whichever thread linted them; the first fatal result ends the run.
        for (std::size_t i = 0; i < files.size(); ++i) {
            FileLint& result = results[i];
            if (result.fatal) {
                fatal = result.fatal;
                return;
            }
            if (verbose) fmt::print(stderr, "mxlint: linted {} ({} finding(s))\n", files[i].string(), result.findings.size());
            report.files.push_back(displayPath(files[i].string()));
            for (Finding& f : result.findings) report.findings.push_back(std::move(f));
        }
        for (const fs::path& folder : packages) {
            FileLint result = linter.lintPackage(folder);
            if (result.fatal) {
                fatal = result.fatal;
                return;
            }
            if (verbose) fmt::print(stderr, "mxlint: checked package {} ({} finding(s))\n", folder.string(), result.findings.size());
            report.files.push_back(displayPath(manifestFileOf(folder).string()));
            for (Finding& f : result.findings) report.findings.push_back(std::move(f));
        }
    };
    lintAll();
    if (fatal) return couldNotRun(*fatal);
    if (fix || diff) {
        // Only what would be reported is fixed: baselined findings stay as they are.
        std::vector<Finding> fixable = report.findings;
        if (baseline) fixable = applyBaseline(*baseline, std::move(fixable), projectPaths, {}).kept;
        FixOptions fixOptions;
        fixOptions.write = !diff;
        // A rename reaches every document linted and, when a renamed definition is in the project, every
        // document under the project root, found as `mxlint ROOT` would find them (hidden, ignored and
        // excluded ones left out). A definition outside the project is not the project's to rename in it.
        fixOptions.documents = files;
        if (std::any_of(fixable.begin(), fixable.end(), [&](const Finding& f) {
                return !f.renameTo.empty() && f.diagnostic.location.file && projectPaths(f.diagnostic.location.path())[0] != '/';
            })) {
            Collected project = collectFiles({root.folder.string()}, collect);
            if (project.error) return couldNotRun(*project.error);
            fixOptions.documents.insert(fixOptions.documents.end(), project.files.begin(), project.files.end());
            fixOptions.unseen = project.unseen;
        }
        FixResult fixed = applyFixes(fixable, fixOptions);
        // What changed is printed unless -q; what could not be done always is.
        if (!quiet) {
            for (const std::string& line : fixed.renamed) fmt::print(stderr, "mxlint: {}\n", line);
            for (const std::string& line : fixed.upgraded) fmt::print(stderr, "mxlint: {}\n", line);
            for (const std::string& line : fixed.written) fmt::print(stderr, "mxlint: {}\n", line);
        }
        for (const std::string& line : fixed.skipped) fmt::print(stderr, "mxlint: {}\n", line);
        for (const Diagnostic& d : fixed.errors) fmt::print(stderr, "mxlint: error: {}\n", d.message);
        if (!fixed.errors.empty()) return cli::kExitUsage;
        if (diff) {
            std::string text;
            for (const FixResult::Change& c : fixed.changes) text += unifiedDiff(c.before, c.after, displayPath(c.file.string()));
            if (!emit(outputFile, text)) return cli::kExitUsage;
            return fixed.changes.empty() ? cli::kExitOk : cli::kExitFindings;
        }
        // Report what remains: the files as they are now, read afresh.
        if (!fixed.written.empty()) {
            lintAll();
            if (fatal) return couldNotRun(*fatal);
        }
    }

    // The project paths of the files linted: a baseline's entries for other files are neither stale nor
    // dropped by --write-baseline.
    std::set<std::string> linted;
    for (const std::string& file : report.files) linted.insert(projectPaths(file));
    if (!writeBaselineFile.empty()) {
        std::optional<Baseline> previous;
        std::error_code ec;
        if (fs::exists(writeBaselineFile, ec)) {
            BaselineResult read = readBaseline(writeBaselineFile);
            if (read.error) {
                fmt::print(stderr, "mxlint: error: --write-baseline: '{}' exists and is not a baseline ({}); not overwritten\n",
                           writeBaselineFile, read.error->message);
                return cli::kExitUsage;
            }
            previous = std::move(read.baseline);
        }
        std::size_t stale = 0, kept = 0;
        if (previous) {
            BaselineMatch match = applyBaseline(*previous, report.findings, projectPaths, linted);
            stale = match.stale.size();
            for (const BaselineEntry& e : previous->entries) kept += linted.count(e.file) ? 0 : 1;
        }
        if (auto error = writeFileAtomically(writeBaselineFile, formatBaseline(report.findings, projectPaths,
                                                                              previous ? &*previous : nullptr, linted))) {
            fmt::print(stderr, "mxlint: error: {}\n", error->message);
            return cli::kExitUsage;
        }
        if (!quiet)
            fmt::print(stderr, "mxlint: recorded {} finding(s) in {}{}\n", report.findings.size(), writeBaselineFile,
                       previous ? fmt::format(" (dropped {} stale entr{}, kept {} of files not linted)", stale,
                                              stale == 1 ? "y" : "ies", kept)
                                : std::string());
        return cli::kExitOk;
    }
    std::size_t hidden = 0;
    if (baseline) {
        BaselineMatch match = applyBaseline(*baseline, std::move(report.findings), projectPaths, linted);
        report.findings = std::move(match.kept);
        hidden = match.hidden;
        const Rule* rule = findRule("lint/stale-baseline");
        ConfigResult config = keptLinters->back()->configFor(baselineFile);
        if (rule && !config.error)
            if (auto severity = effectiveSeverity(*rule, options, config.config ? &*config.config : nullptr, baselineFile)) {
                std::vector<Finding> stale = staleBaselineFindings(*baseline, match.stale, *severity);
                report.findings.insert(report.findings.end(), stale.begin(), stale.end());
            }
    }
    Counts counts = countFindings(report.findings);

    std::string text;
    if (format == "text") {
        if (statistics) {
            text = formatStatistics(report.findings);
        } else {
            LintReport shown = report;
            if (quiet)
                shown.findings.erase(std::remove_if(shown.findings.begin(), shown.findings.end(),
                                                    [](const Finding& f) { return f.diagnostic.severity != Severity::Error; }),
                                     shown.findings.end());
            text = formatReport(shown, ReportFormat::Text, outputFile.empty() && cli::useColor(stdout, noColor));
        }
    } else {
        ReportFormat f = format == "json" ? ReportFormat::Json : format == "sarif" ? ReportFormat::Sarif
                       : format == "gitlab" ? ReportFormat::Gitlab : format == "junit" ? ReportFormat::Junit : ReportFormat::Github;
        text = formatReport(report, f);
        if (statistics) fmt::print(stderr, "{}", formatStatistics(report.findings));
    }
    if (!emit(outputFile, text)) return cli::kExitUsage;
    if (!quiet) {
        std::string baselineNote = baseline ? fmt::format(", {} hidden by the baseline", hidden) : std::string();
        fmt::print(stderr, "mxlint: {} file(s) checked, {} error(s), {} warning(s), {} info(s){}\n", report.files.size(),
                   counts.errors, counts.warnings, counts.infos, baselineNote);
    }
    return counts.errors > 0 ? cli::kExitFindings : cli::kExitOk;
}
