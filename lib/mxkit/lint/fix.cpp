#include "mxkit/lint/fix.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>

#include <fmt/core.h>

#include "mxkit/io/reader.h"
#include "mxkit/io/writer.h"
#include "mxkit/lint/linter.h"
#include "mxkit/resolve/canonical_path.h"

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

std::optional<std::string> readText(const fs::path& file) {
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

FixResult applyFixes(const std::vector<Finding>& findings) {
    FixResult result;
    // The renames per scope: a library folder, or a single file outside any library.
    struct Scope {
        std::vector<fs::path> files;
        std::map<fs::path, std::vector<Rename>> definedIn;  // canonical file -> its renames
        std::vector<Rename> all;
    };
    std::map<fs::path, Scope> scopes;
    std::set<std::pair<fs::path, std::string>> seen;
    for (const Finding& f : findings) {
        if (f.renameTo.empty()) continue;
        std::string category = categoryOfRule(f.diagnostic.code);
        if (category.empty() || f.element.empty() || f.element.find('/') != std::string::npos) continue;
        fs::path file = canonicalPath(f.diagnostic.location.path());
        if (!seen.insert({file, f.element}).second) continue;  // the same file linted twice
        LibraryContext library = findLibraryContext(file);
        fs::path key = library.folder.empty() ? file : canonicalPath(library.folder);
        Scope& scope = scopes[key];
        if (scope.files.empty()) {
            if (library.folder.empty()) {
                scope.files.push_back(file);
            } else {
                std::error_code ec;
                for (auto it = fs::recursive_directory_iterator(key, fs::directory_options::skip_permission_denied, ec);
                     !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
                    if (it->path().extension() == ".mtlx" && it->is_regular_file(ec)) scope.files.push_back(canonicalPath(it->path()));
                std::sort(scope.files.begin(), scope.files.end());
            }
        }
        Rename r{category, f.element, f.renameTo};
        scope.definedIn[file].push_back(r);
        scope.all.push_back(r);
    }

    for (auto& [key, scope] : scopes) {
        // Names already taken in the scope: a rename onto one would make a duplicate definition.
        std::set<std::string> taken;
        for (const fs::path& file : scope.files) {
            ReadResult read = readDocumentFromFile(file);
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
        std::vector<std::pair<fs::path, std::string>> pending;
        std::vector<std::size_t> counts;
        bool failed = false;
        for (const fs::path& file : scope.files) {
            std::optional<std::string> text = readText(file);
            if (!text) {
                Diagnostic d;
                d.severity = Severity::Error;
                d.code = "fix/unreadable";
                d.message = fmt::format("cannot read '{}' to update its references; nothing in its library was changed", file.string());
                result.errors.push_back(std::move(d));
                failed = true;
                break;
            }
            auto here = acceptedIn.find(file);
            std::size_t changes = renameInText(*text, here == acceptedIn.end() ? std::vector<Rename>{} : here->second, accepted);
            if (changes == 0) continue;
            if (::access(file.parent_path().c_str(), W_OK) != 0) {
                Diagnostic d;
                d.severity = Severity::Error;
                d.code = "fix/unwritable";
                d.message = fmt::format("cannot write in '{}'; nothing in its library was changed", file.parent_path().string());
                result.errors.push_back(std::move(d));
                failed = true;
                break;
            }
            pending.emplace_back(file, std::move(*text));
            counts.push_back(changes);
        }
        if (failed) {
            result.renamed.resize(renamedBefore);
            continue;
        }
        for (std::size_t k = 0; k < pending.size(); ++k) {
            if (auto error = writeFileAtomically(pending[k].first, pending[k].second)) {
                result.errors.push_back(*error);
                continue;
            }
            result.written.push_back(fmt::format("wrote {} ({} change(s))", displayPath(pending[k].first.string()), counts[k]));
        }
    }
    return result;
}

}  // namespace mxkit::lint
