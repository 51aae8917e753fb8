#include "mxkit/lint/fix.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>

#include <fmt/core.h>

#include "mxkit/io/pending_files.h"
#include "mxkit/io/reader.h"
#include "mxkit/io/writer.h"
#include "mxkit/lint/linter.h"
#include "mxkit/resolve/canonical_path.h"
#include "mxkit/io/upgrade.h"

namespace fs = std::filesystem;

namespace mxkit::lint {
namespace {

bool startsAt(const std::string& text, std::size_t at, std::string_view what) { return text.compare(at, what.size(), what) == 0; }

std::size_t skipPast(const std::string& text, std::size_t from, std::string_view end) {
    std::size_t at = text.find(end, from);
    return at == std::string::npos ? text.size() : at + end.size();
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string categoryOfRule(const std::string& rule) {
    if (rule == "naming/nodedef") return "nodedef";
    if (rule == "naming/implementation") return "implementation";
    if (rule == "naming/nodegraph") return "nodegraph";
    return {};
}

Diagnostic fixError(const char* code, std::string message) {
    Diagnostic d;
    d.severity = Severity::Error;
    d.code = code;
    d.message = std::move(message);
    return d;
}

std::optional<std::string> readText(const fs::path& file, const FixOptions& options) {
    if (auto open = options.texts.find(file); open != options.texts.end()) return open->second;
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

std::size_t renameInText(std::string& text, const std::vector<Rename>& definedHere, const std::vector<Rename>& all) {
    struct Edit {
        std::size_t from, to;
        std::string value;
    };
    std::vector<Edit> edits;
    std::size_t i = 0;
    const std::size_t n = text.size();
    while (i < n) {
        if (text[i] != '<') {
            ++i;
            continue;
        }
        if (startsAt(text, i, "<!--")) { i = skipPast(text, i + 4, "-->"); continue; }
        if (startsAt(text, i, "<![CDATA[")) { i = skipPast(text, i + 9, "]]>"); continue; }
        if (startsAt(text, i, "<?")) { i = skipPast(text, i + 2, "?>"); continue; }
        if (startsAt(text, i, "<!") || startsAt(text, i, "</")) { i = skipPast(text, i + 2, ">"); continue; }
        // A start tag: its name, then name="value" pairs up to '>' or '/>'.
        std::size_t at = i + 1;
        std::size_t nameEnd = at;
        while (nameEnd < n && !isSpace(text[nameEnd]) && text[nameEnd] != '>' && text[nameEnd] != '/') ++nameEnd;
        std::string tag = text.substr(at, nameEnd - at);
        at = nameEnd;
        while (at < n) {
            while (at < n && isSpace(text[at])) ++at;
            if (at >= n || text[at] == '>' || text[at] == '/') break;
            std::size_t attrStart = at;
            while (at < n && text[at] != '=' && !isSpace(text[at]) && text[at] != '>') ++at;
            std::string attr = text.substr(attrStart, at - attrStart);
            while (at < n && isSpace(text[at])) ++at;
            if (at >= n || text[at] != '=') break;  // malformed: leave the rest of the tag alone
            ++at;
            while (at < n && isSpace(text[at])) ++at;
            if (at >= n || (text[at] != '"' && text[at] != '\'')) break;
            char quote = text[at];
            std::size_t valueStart = at + 1;
            std::size_t valueEnd = text.find(quote, valueStart);
            if (valueEnd == std::string::npos) break;
            std::string value = text.substr(valueStart, valueEnd - valueStart);
            const std::vector<Rename>* table = nullptr;
            if (attr == "name") table = &definedHere;
            else if (attr == "nodedef" || attr == "nodegraph" || attr == "inherit") table = &all;
            if (table)
                for (const Rename& r : *table)
                    if (r.from == value && (attr != "name" || r.category == tag)) {
                        edits.push_back({valueStart, valueEnd, r.to});
                        break;
                    }
            at = valueEnd + 1;
        }
        i = at;
    }
    for (auto e = edits.rbegin(); e != edits.rend(); ++e) text.replace(e->from, e->to - e->from, e->value);
    return edits.size();
}

FixResult applyFixes(const std::vector<Finding>& findings, const FixOptions& options) {
    FixResult result;
    // Each file's text as it was and as the fixes leave it, written once every fix is worked out.
    struct Edit {
        std::string before, after;
        std::size_t count = 0;
    };
    std::map<fs::path, Edit> edits;
    // The renames per scope: a library folder, or a single file outside any library.
    struct Scope {
        std::vector<fs::path> files;
        std::map<fs::path, std::vector<Rename>> definedIn;  // canonical file -> its renames
        std::vector<Rename> all;
    };
    std::map<fs::path, Scope> scopes;
    std::set<std::pair<fs::path, std::string>> seen;
    std::set<std::pair<fs::path, fs::path>> searched;  // (scope, library folder or lone file) added to it
    for (const Finding& f : findings) {
        if (f.renameTo.empty()) continue;
        std::string category = categoryOfRule(f.diagnostic.code);
        if (category.empty() || f.element.empty() || f.element.find('/') != std::string::npos) continue;
        fs::path file = canonicalPath(f.diagnostic.location.path());
        if (!seen.insert({file, f.element}).second) continue;  // the same file linted twice
        LibraryContext library = findLibraryContext(file);
        fs::path folder = library.folder.empty() ? fs::path() : canonicalPath(library.folder);
        // With documents given, every rename is made in one scope: a document may use several libraries.
        fs::path key = !options.documents.empty() ? fs::path() : folder.empty() ? file : folder;
        Scope& scope = scopes[key];
        if (searched.insert({key, folder.empty() ? file : folder}).second) {
            if (!options.documents.empty() && searched.insert({key, fs::path()}).second)
                for (const fs::path& document : options.documents) scope.files.push_back(canonicalPath(document));
            if (folder.empty()) {
                scope.files.push_back(file);
            } else {
                std::error_code ec;
                for (auto it = fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, ec);
                     !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
                    if (it->path().extension() == ".mtlx" && it->is_regular_file(ec)) scope.files.push_back(canonicalPath(it->path()));
            }
            std::sort(scope.files.begin(), scope.files.end());
            scope.files.erase(std::unique(scope.files.begin(), scope.files.end()), scope.files.end());
        }
        Rename r{category, f.element, f.renameTo};
        scope.definedIn[file].push_back(r);
        scope.all.push_back(r);
    }

    for (auto& [key, scope] : scopes) {
        // Names already taken in the scope: a rename onto one would make a duplicate definition.
        std::set<std::string> taken;
        for (const fs::path& file : scope.files) {
            auto open = options.texts.find(file);
            ReadResult read = open != options.texts.end() ? readDocumentFromString(open->second, file.string())
                                                          : readDocumentFromFile(file);
            if (!read.document) continue;
            for (const Element* e : read.document->root.childElements())
                if (!e->name().empty()) taken.insert(std::string(e->name()));
        }
        std::size_t renamedBefore = result.renamed.size();
        std::vector<Rename> accepted;
        std::map<fs::path, std::vector<Rename>> acceptedIn;
        std::set<std::string> claimed;
        for (auto& [file, renames] : scope.definedIn)
            for (const Rename& r : renames) {
                if (taken.count(r.to) || claimed.count(r.to)) {
                    result.skipped.push_back(fmt::format("{}: not renamed {} {} to {}: that name is taken", displayPath(file.string()), r.category, r.from, r.to));
                    continue;
                }
                claimed.insert(r.to);
                accepted.push_back(r);
                acceptedIn[file].push_back(r);
                result.renamed.push_back(fmt::format("{}: renamed {} {} to {}", displayPath(file.string()), r.category, r.from, r.to));
            }
        if (accepted.empty()) continue;
        // Every file's new text first, then the writes: a folder that cannot be written stops the scope
        // before any file of it changes, so that definitions and references never disagree.
        std::vector<std::pair<fs::path, Edit>> pending;
        bool failed = false;
        // What cannot be read may refer to a renamed definition: the renames are refused, naming it all.
        std::vector<std::string> unseen;
        std::vector<std::optional<std::string>> texts;
        for (const fs::path& file : scope.files) {
            texts.push_back(readText(file, options));
            if (!texts.back()) unseen.push_back(displayPath(file.string()));
        }
        for (const fs::path& folder : options.unseen) unseen.push_back(displayPath(folder.string()) + "/");
        if (!unseen.empty()) {
            std::string names;
            for (const Rename& r : accepted) names += (names.empty() ? "" : ", ") + r.from;
            std::string files;
            for (const std::string& u : unseen) files += (files.empty() ? "'" : ", '") + u + "'";
            const char* them = accepted.size() == 1 ? "it" : "them";
            result.errors.push_back(fixError(
                "fix/unreadable",
                fmt::format("not renamed {}: cannot read {}, which may refer to {}; no file was changed for {}", names, files, them, them)));
            result.renamed.resize(renamedBefore);
            continue;
        }
        for (std::size_t index = 0; index < scope.files.size(); ++index) {
            const fs::path& file = scope.files[index];
            std::optional<std::string>& text = texts[index];
            auto here = acceptedIn.find(file);
            std::string before = *text;
            std::size_t changes = renameInText(*text, here == acceptedIn.end() ? std::vector<Rename>{} : here->second, accepted);
            if (changes == 0) continue;
            if (::access(file.parent_path().c_str(), W_OK) != 0) {
                result.errors.push_back(fixError(
                    "fix/unwritable",
                    fmt::format("cannot write in '{}'; nothing in its library was changed", file.parent_path().string())));
                failed = true;
                break;
            }
            pending.emplace_back(file, Edit{std::move(before), std::move(*text), changes});
        }
        if (failed) {
            result.renamed.resize(renamedBefore);
            continue;
        }
        for (auto& [file, edit] : pending) edits[file] = std::move(edit);
    }

    // Legacy documents: rewritten as the 1.39 document they upgrade to (after any rename in them).
    std::set<fs::path> upgradeSeen;
    for (const Finding& f : findings) {
        if (f.diagnostic.code != "spec/legacy-version" || !f.diagnostic.location.file) continue;
        fs::path file = canonicalPath(f.diagnostic.location.path());
        if (!upgradeSeen.insert(file).second) continue;
        auto edited = edits.find(file);
        std::optional<std::string> text = edited != edits.end() ? edited->second.after : readText(file, options);
        if (!text) {
            result.errors.push_back(fixError("fix/unreadable", fmt::format("cannot read '{}' to upgrade it", file.string())));
            continue;
        }
        ReadResult read = readDocumentFromString(*text, file.string());
        if (!read.document) continue;  // the lint reported why it does not read
        UpgradeResult upgrade = upgradeDocument(*read.document);
        if (upgrade.status != UpgradeStatus::Upgraded) {
            result.skipped.push_back(fmt::format("{}: not upgraded: MaterialX has no upgrade from version {}",
                                                 displayPath(file.string()), upgrade.fromVersion));
            continue;
        }
        if (options.write && ::access(file.parent_path().c_str(), W_OK) != 0) {
            result.errors.push_back(fixError("fix/unwritable", fmt::format("cannot write in '{}' to upgrade '{}'",
                                                                         file.parent_path().string(),
                                                                         file.filename().string())));
            continue;
        }
        DocumentText upgraded = writeDocumentToString(*read.document);
        if (upgraded.error) {
            result.errors.push_back(*upgraded.error);
            continue;
        }
        Edit& edit = edits[file];
        if (edit.count == 0) edit.before = *text;
        edit.after = std::move(upgraded.text);
        ++edit.count;
        result.upgraded.push_back(fmt::format("{}: upgraded from MaterialX {} to {}", displayPath(file.string()),
                                              upgrade.fromVersion, kCurrentVersion));
        for (const Diagnostic& d : upgrade.diagnostics)
            result.skipped.push_back(fmt::format("{}:{}:{}: {}", displayPath(file.string()), d.location.line,
                                                 d.location.column, d.message));
    }

    // All files or none: a rename written to its definition but not to a reference would break the
    // reference, so one failed write leaves every file as it was.
    PendingFiles pending;
    std::vector<std::string> written;
    for (auto& [file, edit] : edits) {
        result.changes.push_back({file, edit.before, edit.after});
        if (!options.write) continue;
        if (auto error = pending.writeText(file, edit.after)) {
            result.errors.push_back(*error);
            continue;
        }
        written.push_back(fmt::format("wrote {} ({} change(s))", displayPath(file.string()), edit.count));
    }
    if (options.write && !edits.empty()) {
        if (written.size() != edits.size()) {
            pending.discard();
            result.errors.push_back(fixError("fix/unwritten", fmt::format("no file was changed: {} of the {} files to fix could not be written",
                                                                       edits.size() - written.size(), edits.size())));
        } else if (std::optional<Diagnostic> failed = pending.commit()) {
            result.errors.push_back(*failed);  // a rename in a folder already written to: very rare
        } else {
            result.written = std::move(written);
        }
    }
    return result;
}

std::vector<std::string_view> linesOf(std::string_view text) {
    std::vector<std::string_view> out;
    while (!text.empty()) {
        std::size_t end = text.find('\n');
        std::size_t take = end == std::string_view::npos ? text.size() : end + 1;
        out.push_back(text.substr(0, take));
        text.remove_prefix(take);
    }
    return out;
}

std::string unifiedDiff(const std::string& before, const std::string& after, const std::string& label) {
    if (before == after) return {};
    std::vector<std::string_view> a = linesOf(before), b = linesOf(after);
    // The common head and tail cost nothing; the middle is matched by longest common subsequence when it
    // is small enough for the table, else it is shown as replaced whole.
    std::size_t head = 0;
    while (head < a.size() && head < b.size() && a[head] == b[head]) ++head;
    std::size_t tail = 0;
    while (tail < a.size() - head && tail < b.size() - head && a[a.size() - 1 - tail] == b[b.size() - 1 - tail]) ++tail;
    std::size_t n = a.size() - head - tail, m = b.size() - head - tail;
    // ops: ' ' same, '-' only in before, '+' only in after, over the whole texts.
    std::vector<char> ops(head, ' ');
    if (n * m <= std::size_t(16) * 1024 * 1024) {
        std::vector<std::uint32_t> table((n + 1) * (m + 1), 0);
        auto at = [&](std::size_t i, std::size_t j) -> std::uint32_t& { return table[i * (m + 1) + j]; };
        for (std::size_t i = n; i-- > 0;)
            for (std::size_t j = m; j-- > 0;)
                at(i, j) = a[head + i] == b[head + j] ? at(i + 1, j + 1) + 1 : std::max(at(i + 1, j), at(i, j + 1));
        std::size_t i = 0, j = 0;
        while (i < n || j < m) {
            if (i < n && j < m && a[head + i] == b[head + j]) {
                ops.push_back(' ');
                ++i, ++j;
            } else if (i < n && (j == m || at(i + 1, j) >= at(i, j + 1))) {
                ops.push_back('-');
                ++i;
            } else {
                ops.push_back('+');
                ++j;
            }
        }
    } else {
        ops.insert(ops.end(), n, '-');
        ops.insert(ops.end(), m, '+');
    }
    ops.insert(ops.end(), tail, ' ');

    std::string out = "--- " + label + "\n+++ " + label + " (fixed)\n";
    constexpr std::size_t kContext = 3;
    std::size_t k = 0;
    while (k < ops.size()) {
        if (ops[k] == ' ') {
            ++k;
            continue;
        }
        // A hunk: from kContext lines before this change to kContext after the last change within reach.
        std::size_t start = k >= kContext ? k - kContext : 0, end = k;
        while (end < ops.size()) {
            std::size_t same = 0;
            while (end + same < ops.size() && ops[end + same] == ' ') ++same;
            if (end + same == ops.size() || same > 2 * kContext) {
                end = std::min(ops.size(), end + std::min(same, kContext));
                break;
            }
            end += same;
            while (end < ops.size() && ops[end] != ' ') ++end;
        }
        // Line numbers of the hunk's first line in each text.
        std::size_t lineA = 0, lineB = 0;
        for (std::size_t q = 0; q < start; ++q) {
            if (ops[q] != '+') ++lineA;
            if (ops[q] != '-') ++lineB;
        }
        std::size_t countA = 0, countB = 0;
        std::string body;
        for (std::size_t q = start, ia = lineA, ib = lineB; q < end; ++q) {
            std::string_view line = ops[q] == '+' ? b[ib] : a[ia];
            if (ops[q] != '+') ++ia, ++countA;
            if (ops[q] != '-') ++ib, ++countB;
            body += ops[q];
            body += line;
            if (line.empty() || line.back() != '\n') body += "\n\\ No newline at end of file\n";
        }
        out += fmt::format("@@ -{},{} +{},{} @@\n", countA ? lineA + 1 : lineA, countA, countB ? lineB + 1 : lineB, countB);
        out += body;
        k = end;
    }
    return out;
}

}  // namespace mxkit::lint
