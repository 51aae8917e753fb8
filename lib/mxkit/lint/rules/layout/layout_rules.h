#pragma once
// What the layout/ rules share: where the linted file sits in its library folder (LintContext::library)
// and the seed's layout, libname/libname_defs.mtlx, libname/libname_*.mtlx, libname/<target>/
// libname_<target>[_*]_impl.mtlx.

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "mxkit/archive/file_tree.h"
#include "mxkit/io/reader.h"
#include "mxkit/lint/context.h"
#include "mxkit/resolve/canonical_path.h"
#include "mxkit/resolve/loader.h"

namespace mxkit::lint::layout {

namespace fs = std::filesystem;

using mxkit::canonicalPath;

// The linted file relative to its library folder ("genglsl/foo_genglsl_impl.mtlx"); empty outside one.
inline fs::path relativeToLibrary(const LintContext& context) {
    if (context.library.folder.empty()) return {};
    return canonicalPath(context.file).lexically_relative(canonicalPath(context.library.folder));
}

inline fs::path definitionsFile(const LintContext& context) {
    return context.library.folder / (context.library.name + "_defs.mtlx");
}

// Every file `file` XIncludes, directly or through the files it includes (hrefs taken relative to the
// including file, then through the search path), canonical; unreadable files are skipped. Files of the
// library set are taken as the set read them (a library's defs file is asked about for each of its files).
inline std::set<fs::path> includeClosure(const fs::path& file, const SearchPath& searchPath,
                                         const LibrarySet* libraries = nullptr) {
    std::set<fs::path> seen;
    std::vector<fs::path> pending{canonicalPath(file)};
    while (!pending.empty()) {
        fs::path current = pending.back();
        pending.pop_back();
        const LibraryFile* known = libraries ? libraries->findFile(current) : nullptr;
        ReadResult read;
        if (!known || !known->document) read = readDocumentFromFile(current);
        const Document* document = known && known->document ? known->document : read.document ? &*read.document : nullptr;
        if (!document) continue;
        const std::string& prefix = document->xincludePrefix;
        forEachElement(document->root, [&](const Element& e, const std::vector<const Element*>&) {
            if (!isIncludeElement(e, prefix)) return;
            std::string href(e.attribute("href"));
            if (href.empty()) return;
            fs::path folder = current.parent_path();
            auto found = searchPath.find(href, &folder);
            if (!found) return;
            fs::path c = canonicalPath(*found);
            if (seen.insert(c).second) pending.push_back(c);
        });
    }
    return seen;
}

// Whether `file` is a file: on disk, or an entry of an archive ("pkg.zip!/lib/lib_defs.mtlx"), so that a
// library linted inside an archive is checked as its folder would be.
inline bool isFile(const fs::path& file) {
    std::error_code ec;
    return fs::is_regular_file(file, ec) || isArchiveMemberFile(file);
}

// The .mtlx files of a folder on disk or inside an archive, canonical and sorted; with `recursive`, those
// below it too.
inline std::vector<fs::path> mtlxFiles(const fs::path& folder, bool recursive) {
    std::vector<fs::path> files;
    if (std::optional<ArchiveMemberPath> member = splitArchiveMemberPath(folder)) {
        std::shared_ptr<const FileTree> archive = sharedArchive(member->archive);
        const std::string prefix = member->entry.empty() ? std::string() : member->entry + "/";
        if (archive)
            for (const std::string& entry : archive->files()) {
                if (entry.compare(0, prefix.size(), prefix) != 0 || fs::path(entry).extension() != ".mtlx") continue;
                if (!recursive && entry.find('/', prefix.size()) != std::string::npos) continue;
                files.push_back(canonicalPath(archiveMemberPath(member->archive, entry)));
            }
    } else {
        std::error_code ec;
        auto collect = [&](auto it) {
            for (; !ec && it != decltype(it)(); it.increment(ec))
                if (it->path().extension() == ".mtlx" && it->is_regular_file(ec)) files.push_back(canonicalPath(it->path()));
        };
        if (recursive)
            collect(fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, ec));
        else
            collect(fs::directory_iterator(folder, fs::directory_options::skip_permission_denied, ec));
    }
    std::sort(files.begin(), files.end());
    return files;
}

inline bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }
inline bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The targets of an implementation element: its target attribute, comma-separated.
inline std::vector<std::string> targetsOf(const Element& implementation) {
    std::vector<std::string> out;
    std::string list(implementation.attribute("target"));
    std::size_t start = 0;
    while (start < list.size()) {
        std::size_t comma = list.find(',', start);
        std::string t = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        t.erase(0, t.find_first_not_of(' '));
        t.erase(t.find_last_not_of(' ') + 1);
        if (!t.empty()) out.push_back(t);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

}  // namespace mxkit::lint::layout
