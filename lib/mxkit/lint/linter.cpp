#include "mxkit/lint/linter.h"

#include "mxkit/library/core_libraries.h"
#include "mxkit/archive/file_tree.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <set>
#include <thread>

#include <fmt/core.h>

#include "mxkit/io/reader.h"
#include "mxkit/library/default_libraries.h"
#include "mxkit/resolve/canonical_path.h"
#include "mxkit/io/upgrade.h"

namespace fs = std::filesystem;

namespace mxkit::lint {
namespace {

// ---- Suppression comments ------------------------------------------------------------------------------

// <!-- mxlint: disable=RULE[,RULE] --> covers the next element and its children: the text from that
// element's '<' up to the next node after it. disable-file covers the whole file.
struct Suppression {
    std::string pattern;
    SourceLocation comment;
    bool wholeFile = false;
    std::uint32_t fromLine = 0, fromColumn = 0;  // the covered range [from, to); to 0 = end of file
    std::uint32_t toLine = 0, toColumn = 0;
    bool used = false;
};

bool before(std::uint32_t line, std::uint32_t column, std::uint32_t otherLine, std::uint32_t otherColumn) {
    return line < otherLine || (line == otherLine && column < otherColumn);
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

std::vector<std::string> splitList(std::string_view text) {
    std::vector<std::string> items;
    while (!text.empty()) {
        std::size_t comma = text.find(',');
        std::string_view item = trim(text.substr(0, comma));
        if (!item.empty()) items.emplace_back(item);
        if (comma == std::string_view::npos) break;
        text.remove_prefix(comma + 1);
    }
    return items;
}

void collectSuppressions(const Element& parent, const SourceLocation* parentEnd, std::vector<Suppression>& out) {
    const auto& kids = parent.children;
    for (std::size_t i = 0; i < kids.size(); ++i) {
        const Element& child = kids[i];
        // Where the text after this child starts: the next located sibling, or what follows the parent.
        const SourceLocation* next = parentEnd;
        for (std::size_t j = i + 1; j < kids.size(); ++j)
            if (!kids[j].isElement() || kids[j].location.known()) {
                if (kids[j].location.known()) {
                    next = &kids[j].location;
                    break;
                }
            }
        if (child.isElement()) {
            collectSuppressions(child, next, out);
            continue;
        }
        if (!child.isComment()) continue;
        std::string_view text = trim(child.text);
        if (text.substr(0, 7) != "mxlint:") continue;
        text = trim(text.substr(7));
        bool wholeFile = false;
        if (text.substr(0, 13) == "disable-file=") {
            wholeFile = true;
            text.remove_prefix(13);
        } else if (text.substr(0, 8) == "disable=") {
            text.remove_prefix(8);
        } else {
            continue;
        }
        const Element* target = nullptr;
        const SourceLocation* targetEnd = parentEnd;
        if (!wholeFile) {
            for (std::size_t j = i + 1; j < kids.size(); ++j)
                if (kids[j].isElement()) {
                    target = &kids[j];
                    targetEnd = parentEnd;
                    for (std::size_t k = j + 1; k < kids.size(); ++k)
                        if (kids[k].location.known()) {
                            targetEnd = &kids[k].location;
                            break;
                        }
                    break;
                }
        }
        for (std::string& pattern : splitList(text)) {
            Suppression s;
            s.pattern = std::move(pattern);
            s.comment = child.location;
            s.wholeFile = wholeFile;
            if (target) {
                s.fromLine = target->location.line;
                s.fromColumn = target->location.column;
                if (targetEnd) {
                    s.toLine = targetEnd->line;
                    s.toColumn = targetEnd->column;
                }
            } else if (!wholeFile) {
                // Nothing follows: the comment covers nothing and is reported as unused.
                s.fromLine = s.toLine = s.fromColumn = s.toColumn = 1;
            }
            out.push_back(std::move(s));
        }
    }
}

bool covers(const Suppression& s, const Finding& finding, const std::string& file) {
    if (!ruleMatches(s.pattern, finding.diagnostic.code)) return false;
    const SourceLocation& at = finding.diagnostic.location;
    if (at.file && at.path() != file) return false;
    if (s.wholeFile) return true;
    if (!at.known()) return false;
    if (before(at.line, at.column, s.fromLine, s.fromColumn)) return false;
    return s.toLine == 0 || before(at.line, at.column, s.toLine, s.toColumn);
}

// True when the element holds an XInclude anywhere below it. (A plain walk that stops at the first one:
// every linted file is asked, and forEachElement keeps an ancestor list this needs not.)
bool holdsInclude(const Element& parent, std::string_view prefix) {
    for (const Element& child : parent.children)
        if (child.isElement() && (isIncludeElement(child, prefix) || holdsInclude(child, prefix))) return true;
    return false;
}

// True when the document holds an XInclude anywhere, so that expanding its includes would change it.
bool hasIncludes(const Document& document) { return holdsInclude(document.root, document.xincludePrefix); }

const Rule* unusedSuppressionRule() { return findRule("lint/unused-suppression"); }

}  // namespace

// ---- Library context -----------------------------------------------------------------------------------

namespace {

// The library folder `found` (absolute, lexically normal; an ancestor of `dir`, the folder of `file` made
// so), spelled as `file` is when that spelling can be had by dropping plain trailing names and names the
// same folder (a ".." after a link would not); else `found`. A library set spells its files after its
// root, and the linter lints a library's file from its set's read only when the spellings agree (the
// read's locations name the file): a folder given as "../libs" or "corpus/libs" would otherwise have
// every library file read twice.
fs::path spelledLike(const fs::path& file, fs::path dir, const fs::path& found) {
    fs::path spelled = file.parent_path();
    for (; dir != found; dir = dir.parent_path()) {
        fs::path name = spelled.filename();
        if (spelled.empty() || name.empty() || name == "." || name == ".." || dir == dir.parent_path()) return found;
        spelled = spelled.parent_path();
    }
    fs::path last = spelled.filename();
    if (last.empty() || last == "." || last == "..") return found;
    // Without a "..", the spelling names the folder found; with one, it does unless a link is in the way.
    bool dotDot = std::any_of(spelled.begin(), spelled.end(), [](const fs::path& part) { return part == ".."; });
    return !dotDot || canonicalPath(spelled) == canonicalPath(found) ? spelled : found;
}

}  // namespace

namespace {

// The library of an archive's entry: the nearest folder above it, inside the archive, that holds a
// *_defs.mtlx, spelled as a folder of the archive ("pkg.zip!/mylib"), which library sets load as a root.
LibraryContext archiveLibraryContext(const ArchiveMemberPath& member) {
    std::shared_ptr<const FileTree> tree = sharedArchive(member.archive);
    if (!tree) return {};
    for (fs::path dir = fs::path(member.entry).parent_path();; dir = dir.parent_path()) {
        std::string prefix = dir.empty() ? std::string() : dir.generic_string() + "/";
        for (const std::string& name : tree->files()) {
            if (name.compare(0, prefix.size(), prefix) != 0 || name.find('/', prefix.size()) != std::string::npos) continue;
            if (name.size() > prefix.size() + 10 && name.compare(name.size() - 10, 10, "_defs.mtlx") == 0)
                return {archiveMemberPath(member.archive, dir.generic_string()),
                        dir.empty() ? member.archive.stem().string() : dir.filename().string()};
        }
        if (dir.empty()) return {};
    }
}

}  // namespace

LibraryContext findLibraryContext(const fs::path& file, LibraryContextCache* cache) {
    if (file.native().find('!') != std::string::npos)
        if (std::optional<ArchiveMemberPath> member = splitArchiveMemberPath(file)) return archiveLibraryContext(*member);
    std::error_code ec;
    const fs::path start = fs::absolute(file, ec).lexically_normal().parent_path();
    fs::path dir = start;
    std::vector<fs::path> asked;  // folders looked at on the way up, all in the library found (or none)
    LibraryContext library;  // its folder absolute, as the cache keeps it; spelled like `file` at the end
    for (; !dir.empty(); dir = dir.parent_path()) {
        if (cache) {
            auto known = cache->folders.find(dir.native());
            if (known != cache->folders.end()) {
                library = known->second;
                break;
            }
            asked.push_back(dir);
        }
        bool holdsDefs = false;
        for (auto it = fs::directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
             !ec && !holdsDefs && it != fs::directory_iterator(); it.increment(ec)) {
            std::string name = it->path().filename().string();
            holdsDefs = name.size() > 10 && name.compare(name.size() - 10, 10, "_defs.mtlx") == 0;
        }
        // The folders of MaterialX's own libraries count too, although some (bxdf) hold no *_defs.mtlx.
        if (holdsDefs || (isOfficialLibraryName(dir.filename().string()) && dir.parent_path().filename() == "libraries")) {
            library = {dir, dir.filename().string()};
            break;
        }
        ec.clear();
        if (dir == dir.parent_path()) break;
    }
    if (cache)
        for (const fs::path& folder : asked) cache->folders.emplace(folder.native(), library);
    if (library.folder.empty()) return library;
    if (!cache) {
        library.folder = spelledLike(file, start, library.folder);
        return library;
    }
    auto [spelling, added] = cache->spellings.try_emplace(file.parent_path().native());
    if (added) spelling->second = spelledLike(file, start, library.folder);
    library.folder = spelling->second;
    return library;
}

std::string displayPath(const std::string& path) { return DisplayPaths()(path); }

DisplayPaths::DisplayPaths() {
    std::error_code ec;
    fs::path cwd = fs::current_path(ec);
    if (!ec) workingFolder_ = std::move(cwd);
}

namespace {

// Whether an absolute path is lexically normal already: no empty, "." or ".." names and no trailing '/'.
bool isPlainAbsolute(std::string_view p) {
    if (p.size() < 2 || p.front() != '/' || p.back() == '/') return false;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p[i] != '/') continue;
        std::string_view name = p.substr(i + 1, p.find('/', i + 1) - (i + 1));
        if (name.empty() || name == "." || name == "..") return false;
    }
    return true;
}

}  // namespace

const std::string& DisplayPaths::operator()(const std::string& path) {
    auto [it, inserted] = shown_.try_emplace(path);
    if (!inserted) return it->second;
    it->second = path;
    if (!workingFolder_) return it->second;
    // A plain absolute path needs no path arithmetic: below the working folder it is the rest of it, and
    // elsewhere it stays as given (lexically_relative would start with ".."). A report names every linted
    // file, and the arithmetic cost more than the rest of reporting it.
    if (const std::string& cwd = workingFolder_->native(); isPlainAbsolute(path) && isPlainAbsolute(cwd)) {
        if (path == cwd)
            it->second = ".";
        else if (path.size() > cwd.size() + 1 && path.compare(0, cwd.size(), cwd) == 0 && path[cwd.size()] == '/')
            it->second = path.substr(cwd.size() + 1);
        return it->second;
    }
    fs::path p(path);
    if (!p.is_absolute()) return it->second;
    fs::path relative = p.lexically_normal().lexically_relative(*workingFolder_);
    if (!relative.empty() && *relative.begin() != "..") it->second = relative.string();
    return it->second;
}

// ---- Severity and selection ----------------------------------------------------------------------------

std::optional<Severity> effectiveSeverity(const Rule& rule, const LintOptions& options, const LintConfig* config,
                                          const fs::path& file) {
    auto anyMatches = [&](const std::vector<std::string>& patterns) {
        return std::any_of(patterns.begin(), patterns.end(), [&](const std::string& p) { return ruleMatches(p, rule.id); });
    };
    const std::optional<std::vector<std::string>>& select = options.select ? options.select : config ? config->select : options.select;
    if (select && !anyMatches(*select)) return std::nullopt;
    if (anyMatches(options.ignore)) return std::nullopt;
    std::optional<Severity> severity = rule.severity;
    if (config) {
        if (anyMatches(config->ignore)) return std::nullopt;
        fs::path base = config->file.parent_path();
        std::error_code ec;
        std::string relative = fs::absolute(file, ec).lexically_normal().lexically_relative(fs::absolute(base, ec).lexically_normal()).generic_string();
        std::string name = file.filename().string();
        for (const auto& [glob, rules] : config->perFileIgnores) {
            bool hit = glob.find('/') == std::string::npos ? globMatches(glob, name) : globMatches(glob, relative);
            if (hit && anyMatches(rules)) return std::nullopt;
        }
        // The most specific override wins: an id over its family; later entries over earlier ones.
        std::size_t best = 0;
        for (const auto& [pattern, level] : config->severity)
            if (ruleMatches(pattern, rule.id) && pattern.size() >= best) {
                best = pattern.size();
                severity = level;
            }
    }
    if (severity && options.warningsAsErrors && *severity == Severity::Warning) severity = Severity::Error;
    return severity;
}

// ---- Linter --------------------------------------------------------------------------------------------

Linter::Linter(LintOptions options) : options_(std::move(options)) {}
Linter::~Linter() = default;

ConfigResult Linter::configFor(const fs::path& path) {
    if (!options_.useConfig) return {};
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<fs::path> file = options_.configFile ? options_.configFile : findConfig(path);
    if (!file) return {};
    auto found = configs_.find(*file);
    if (found == configs_.end()) found = configs_.emplace(*file, readConfig(*file)).first;
    return found->second;
}

SearchPath Linter::searchPathFor(const LintConfig* config) const {
    SearchPath searchPath;
    for (const fs::path& p : options_.paths) searchPath.addPath(p);
    if (config)
        for (const fs::path& p : config->paths) searchPath.addPath(p);
    if (options_.environmentSearchPath) searchPath.addEnvironmentFromProcess();
    for (const fs::path& l : options_.libraries) searchPath.addLibraryRoot(l);
    if (config)
        for (const fs::path& l : config->libraries) searchPath.addLibraryRoot(l);
    if (options_.useDefaultLibraries)
        if (auto root = embeddedLibraryRoot()) searchPath.addLibraryRoot(*root);
    return searchPath;
}

namespace {

bool isBelow(const fs::path& inner, const fs::path& outer) {
    fs::path a = canonicalPath(inner), b = canonicalPath(outer);
    auto [stop, ignored] = std::mismatch(b.begin(), b.end(), a.begin(), a.end());
    return stop == b.end();
}

}  // namespace

const LibrarySet& Linter::librariesFor(const LibraryContext& requested, const LintConfig* config) {
    LibraryContext library = requested;
    std::vector<fs::path> extra = options_.libraries;
    if (config) extra.insert(extra.end(), config->libraries.begin(), config->libraries.end());
    // A library inside a root that is loaded anyway (a --library root, the embedded libraries) is already
    // in the set of files outside any library: share that set rather than loading everything again.
    if (!library.folder.empty()) {
        bool inLoadedRoot = std::any_of(extra.begin(), extra.end(), [&](const fs::path& r) { return isBelow(library.folder, r); });
        if (!inLoadedRoot && options_.useDefaultLibraries)
            if (auto root = embeddedLibraryRoot()) inLoadedRoot = isBelow(library.folder, *root);
        if (inLoadedRoot) library = {};
    }
    LibraryKey key{library.folder, extra};
    // Each set is built once, by the first thread that needs it; a thread that needs a set being built
    // waits for it, while sets for other libraries are built at the same time.
    LibrarySlot* slot = nullptr;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        std::unique_ptr<LibrarySlot>& entry = librarySets_[key];
        if (!entry) entry = std::make_unique<LibrarySlot>();
        slot = entry.get();
    }
    std::call_once(slot->built, [&] { slot->set = buildLibrarySet(library, key.extra, config); });
    return *slot->set;
}

std::unique_ptr<LibrarySet> Linter::buildLibrarySet(const LibraryContext& library, const std::vector<fs::path>& extraRoots,
                                                    const LintConfig* config) const {
    LibraryOptions libraryOptions;
    libraryOptions.searchPath = searchPathFor(config);
    libraryOptions.limits = options_.load.limits;
    auto set = std::make_unique<LibrarySet>(std::move(libraryOptions));
    // The file's own library first, so that its definitions are the ones its documents are checked
    // against; then --library folders; then the embedded libraries, except one the linted library
    // replaces (linting a copy of stdlib checks it against itself, not against mxkit's stdlib).
    if (!library.folder.empty()) set->addRoot(library.folder);
    for (const fs::path& extra : extraRoots) set->addRoot(extra);
    if (options_.useDefaultLibraries) {
        if (auto root = embeddedLibraryRoot()) {
            std::vector<fs::path> entries;
            std::error_code ec;
            for (auto it = fs::directory_iterator(*root, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
                entries.push_back(it->path());
            std::sort(entries.begin(), entries.end());
            for (const fs::path& entry : entries) {
                if (fs::is_directory(entry, ec)) {
                    if (!library.name.empty() && entry.filename() == library.name) continue;
                    set->addRoot(entry);
                } else if (entry.extension() == ".mtlx") {
                    set->addFile(entry);
                }
            }
        }
    }
    return set;
}

std::vector<FileLint> Linter::lintFiles(const std::vector<fs::path>& files, unsigned threads,
                                       const std::function<void(std::size_t, const fs::path&)>& progress) {
    std::vector<FileLint> results(files.size());
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, files.size()));
    // This thread builds the library sets, in the order of the files: the first file's before the other
    // threads start, the others while they lint, and only then lints too. What a set keeps for the run
    // (the libraries' documents and indexes) is so allocated in this thread's malloc arena, the main one:
    // another thread allocates from an arena of its own, which the tools cannot give large pages
    // (apps/common/heap.cpp), and building sets on several threads cost more in page faults than it
    // gained (docs/performance.md). A worker that reaches a file whose set is not built yet waits for it,
    // or builds it itself when this thread has not started it. A file whose set cannot be built (a bad
    // configuration) is left to lintFile, which reports it in its place.
    if (threads > 1) setUp(files.front());
    std::atomic<std::size_t> next{0};
    std::mutex progressMutex;
    std::size_t done = 0;
    // An exception (out of memory) ends the thread's work and is rethrown here once all have stopped, as
    // a loop on one thread would have thrown it.
    std::vector<std::exception_ptr> failures(files.size());
    std::atomic<bool> failed{false};
    auto work = [&] {
        for (std::size_t i; !failed && (i = next++) < files.size();) {
            try {
                results[i] = lintFile(files[i]);
            } catch (...) {
                failures[i] = std::current_exception();
                failed = true;
                return;
            }
            if (progress) {
                std::lock_guard<std::mutex> lock(progressMutex);
                progress(++done, files[i]);
            }
        }
    };
    // One thread is this one; a file at a time needs no others. Whatever this thread throws (no thread to
    // be had, out of memory building a set) waits until the others have stopped.
    std::vector<std::thread> pool;
    std::exception_ptr failure;
    try {
        for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
        if (threads > 1)
            for (std::size_t i = 0; i < files.size() && !failed; ++i) setUp(files[i]);
        work();
    } catch (...) {
        failure = std::current_exception();
        failed = true;
    }
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    for (const std::exception_ptr& fileFailure : failures)
        if (fileFailure) std::rethrow_exception(fileFailure);
    return results;
}

Linter::FileSetup Linter::setUp(const fs::path& file) {
    FileSetup setup;
    setup.config = configFor(file);
    if (setup.config.error) {
        setup.fatal = setup.config.error;
        return setup;
    }
    const LintConfig* config = setup.config.config ? &*setup.config.config : nullptr;
    if (config)
        for (const fs::path& l : config->libraries) {
            std::error_code ec;
            if (!fs::is_directory(l, ec)) {
                Diagnostic d;
                d.code = "config/invalid";
                d.message = fmt::format("library folder '{}' (from {}) does not exist", l.string(), config->file.string());
                setup.fatal = std::move(d);
                return setup;
            }
        }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        // (An archive's entry is left to findLibraryContext each time: its library is looked up inside the
        // archive, which the folder's spelling does not name.)
        bool inArchive = file.native().find('!') != std::string::npos;
        auto known = inArchive ? librariesBySpelling_.end() : librariesBySpelling_.find(file.parent_path().native());
        if (known != librariesBySpelling_.end()) {
            setup.library = known->second;
        } else {
            setup.library = findLibraryContext(file, &libraryContexts_);
            if (!inArchive) librariesBySpelling_.emplace(file.parent_path().native(), setup.library);
        }
    }
    setup.libraries = &librariesFor(setup.library, config);
    return setup;
}

Linter::FileSetting Linter::settingFor(const fs::path& file) {
    FileSetup setup = setUp(file);
    FileSetting setting;
    if (setup.fatal) {
        setting.fatal = std::move(setup.fatal);
        return setting;
    }
    setting.libraries = setup.libraries;
    setting.searchPath = searchPathFor(setup.config.config ? &*setup.config.config : nullptr);
    return setting;
}

FileLint Linter::lintFile(const fs::path& file) { return lint(file, nullptr); }

FileLint Linter::lintText(const fs::path& file, std::string_view text) { return lint(file, &text); }

FileLint Linter::lint(const fs::path& file, const std::string_view* text) {
    FileLint result;
    FileSetup setup = setUp(file);
    if (setup.fatal) {
        result.fatal = std::move(setup.fatal);
        return result;
    }
    const LintConfig* config = setup.config.config ? &*setup.config.config : nullptr;

    SearchPath searchPath = searchPathFor(config);
    LintContext context;
    context.library = setup.library;
    context.libraries = setup.libraries;

    LoadResult loaded;
    std::optional<Document> raw;  // the file alone, kept apart only when expanding its XIncludes changes it
    // A file of a library is in its library set already (as read, immutable): linted from there when
    // expanding includes would not change it, instead of being read a second time.
    std::optional<SharedRead> shared;
    if (!text) shared = sharedLibraryRead(file, options_.load.limits);
    if (shared && shared->document && hasIncludes(*shared->document)) shared.reset();
    ReadResult read;
    if (text) read = readDocumentFromString(*text, file.string(), options_.load.limits);
    else if (!shared) read = readDocumentFromFile(file, options_.load.limits);
    // A legacy file is linted upgraded, as MaterialX reads it (a library's shared read is upgraded already).
    // With XIncludes, expandIncludes upgrades the expanded document from the file as read, so that the
    // file's steps reach what it includes; the file alone (`raw`) is upgraded here.
    std::optional<Document> asRead;
    const bool readHasIncludes = read.document && hasIncludes(*read.document);
    if (readHasIncludes) asRead = *read.document;
    UpgradeResult upgrade;
    if (read.document) upgrade = upgradeDocument(*read.document);
    if (shared && !shared->upgradedFrom.empty()) upgrade = {UpgradeStatus::Upgraded, shared->upgradedFrom, {}};
    if (shared) {
        loaded.diagnostics = shared->diagnostics;
        loaded.files.push_back(shared->document ? fs::path(shared->document->path()) : file);
    } else if (read.document && !readHasIncludes) {
        loaded.document = std::move(read.document);
        loaded.diagnostics = std::move(read.diagnostics);
        loaded.files.push_back(loaded.document->path());
    } else if (read.document) {
        raw = std::move(*read.document);
        loaded = expandIncludes(std::move(*asRead), searchPath, options_.load);
        loaded.diagnostics.insert(loaded.diagnostics.begin(), read.diagnostics.begin(), read.diagnostics.end());
    } else {
        loaded.diagnostics = read.diagnostics;
        loaded.files.push_back(file);
    }
    loaded.diagnostics.insert(loaded.diagnostics.end(), upgrade.diagnostics.begin(), upgrade.diagnostics.end());

    context.file = file;
    context.loaded = &loaded;
    context.document = shared ? shared->document.get() : loaded.document ? &*loaded.document : nullptr;
    context.raw = raw ? &*raw : context.document;
    context.searchPath = &searchPath;
    context.config = config;
    context.targets = options_.targets;
    if (config) context.targets.insert(context.targets.end(), config->targets.begin(), config->targets.end());
    ElementPaths paths;
    if (context.document) paths.addRoot(context.document->root);
    if (context.raw && context.raw != context.document) paths.addRoot(context.raw->root);
    context.paths = &paths;
    if (upgrade.status == UpgradeStatus::Upgraded) context.upgradedFrom = upgrade.fromVersion;
    context.legacy = upgrade.status == UpgradeStatus::Unsupported;
    std::optional<Definitions> definitions;
    if (context.document) {
        definitions.emplace(*context.libraries, context.document);
        context.definitions = &*definitions;
    }

    std::vector<Finding> findings;
    std::vector<std::string_view> enabled;
    for (const Rule* rule : allRules()) {
        std::optional<Severity> severity = effectiveSeverity(*rule, options_, config, file);
        if (severity) enabled.push_back(rule->id);
        if (!rule->check) continue;
        const bool aboutReading = rule->family() == "xml" || rule->family() == "xinclude";
        // Only the rules about reading run on a file that could not be read.
        if (!context.document && !aboutReading) continue;
        if (!severity) continue;
        Findings found(*rule);
        found.setPaths(&paths);
        rule->check(context, found);
        for (Finding& f : found.items()) {
            // Rules walk the document with its XIncludes expanded, so that names resolve into included
            // files; what they find in an included file is that file's business (it is linted on its own),
            // except problems reading it, which are this file's too.
            if (!aboutReading && f.diagnostic.location.file && context.raw &&
                f.diagnostic.location.path() != context.raw->path())
                continue;
            f.diagnostic.severity = *severity;
            f.diagnostic.code = std::string(rule->id);
            findings.push_back(std::move(f));
        }
    }

    // Suppressions in the file itself.
    std::vector<Suppression> suppressions;
    if (context.raw) collectSuppressions(context.raw->root, nullptr, suppressions);
    std::string ownPath = context.raw ? context.raw->path() : file.string();
    std::vector<Finding> kept;
    for (Finding& f : findings) {
        bool hidden = false;
        for (Suppression& s : suppressions)
            if (covers(s, f, ownPath)) {
                s.used = true;
                hidden = true;
            }
        if (!hidden) kept.push_back(std::move(f));
    }
    if (const Rule* unused = unusedSuppressionRule()) {
        std::optional<Severity> severity = effectiveSeverity(*unused, options_, config, file);
        for (const Suppression& s : suppressions) {
            if (!severity || s.used) continue;
            // A suppression of rules that are off for this file anyway is not worth a finding.
            if (patternKnown(s.pattern) && std::none_of(enabled.begin(), enabled.end(), [&](std::string_view id) {
                    return ruleMatches(s.pattern, id);
                }))
                continue;
            Finding f;
            f.diagnostic.severity = *severity;
            f.diagnostic.code = std::string(unused->id);
            f.diagnostic.location = s.comment;
            f.diagnostic.message = patternKnown(s.pattern)
                ? fmt::format("the suppression of '{}' silences nothing", s.pattern)
                : fmt::format("the suppression names '{}', which is no rule or family", s.pattern);
            // An unused suppression can itself be silenced by a file-wide one.
            bool hidden = false;
            for (const Suppression& other : suppressions)
                if (&other != &s && other.wholeFile && ruleMatches(other.pattern, f.diagnostic.code)) hidden = true;
            if (!hidden) kept.push_back(std::move(f));
        }
    }

    std::stable_sort(kept.begin(), kept.end(), [](const Finding& a, const Finding& b) {
        const SourceLocation& x = a.diagnostic.location;
        const SourceLocation& y = b.diagnostic.location;
        return std::make_tuple(x.path(), x.line, x.column, a.diagnostic.code) <
               std::make_tuple(y.path(), y.line, y.column, b.diagnostic.code);
    });
    result.findings = std::move(kept);
    return result;
}

}  // namespace mxkit::lint
