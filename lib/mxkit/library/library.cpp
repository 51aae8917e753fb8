// Loading library files into a LibrarySet and indexing their top-level elements (see library.h for the rules).
#include "mxkit/library/library.h"

#include "mxkit/io/upgrade.h"

#include <algorithm>
#include <future>
#include <iterator>
#include <mutex>
#include <system_error>
#include <tuple>
#include <unordered_map>

#include <sys/stat.h>

#include "mxkit/archive/file_tree.h"
#include "mxkit/library/default_libraries.h"
#include "mxkit/library/document_index.h"
#include "mxkit/resolve/canonical_path.h"
#include "mxkit/resolve/loader.h"

namespace mxkit {
namespace {

// A library file as read, with the index of its definitions (null when it could not be read).
struct LibraryRead {
    SharedRead read;
    std::shared_ptr<const DocumentIndex> index;
};

// Library files read in this process, by the path as given, kept for the process. A linter run builds one
// LibrarySet per library folder it meets, each holding the embedded libraries again: every set shares the
// one model read first (documents are immutable once in a set), and the index of its definitions made with
// it (document_index.h), instead of parsing, copying or indexing it again. An
// entry is taken only while the file keeps its size and modification time and the limits are the same, so
// an edited file is read afresh. A read in progress is in the cache too (as a future), so that two threads
// building library sets at once read a file once: the second waits for the first's result.
struct CachedRead {
    std::uintmax_t size = 0;
    std::int64_t modified = 0;  // nanoseconds since the epoch
    std::uint64_t maxFileBytes = 0;
    std::size_t maxElementDepth = 0;
    std::shared_future<LibraryRead> read;
};

LibraryRead fromRead(ReadResult read) {
    LibraryRead result;
    result.read.diagnostics = std::move(read.diagnostics);
    if (read.document) {
        // A studio's 1.38 library means what MaterialX reads it as; each file from its own version.
        UpgradeResult upgrade = upgradeDocument(*read.document);
        if (upgrade.status == UpgradeStatus::Upgraded) result.read.upgradedFrom = upgrade.fromVersion;
        result.read.document = std::make_shared<const Document>(std::move(*read.document));
        result.index = indexDocument(*result.read.document);
    }
    return result;
}

LibraryRead readFile(const std::filesystem::path& file, const ReadLimits& limits) {
    return fromRead(readDocumentFromFile(file, limits));
}

// An entry of an archive root: read from memory, not cached (the archive has no stamp per entry).
LibraryRead readArchiveFile(const FileTree& archive, const std::filesystem::path& file, const ReadLimits& limits) {
    std::optional<ArchiveMemberPath> member = splitArchiveMemberPath(file);
    std::string name = member ? member->entry : std::string(), why;
    LibraryRead failed;
    // The size the entry declares is checked before anything is read: a header may claim any size.
    if (std::optional<std::uint64_t> size = archive.size(name); size && *size > limits.maxFileBytes) {
        failed.read.diagnostics.push_back(fileTooLarge(file.string(), *size, limits));
        return failed;
    }
    std::optional<std::string> bytes = archive.read(name, &why, limits.maxFileBytes);
    if (!bytes) {
        SourceLocation where;
        where.file = std::make_shared<const std::string>(file.string());
        failed.read.diagnostics.push_back({Severity::Error, "library/archive", why, where, {}});
        return failed;
    }
    return fromRead(readDocumentFromString(*bytes, file.string(), limits));
}

std::mutex& cacheMutex() {
    static std::mutex mutex;
    return mutex;
}

// The index each cached read made of its document, by the document's address: the linter lints a library's
// own files from their shared read (sharedLibraryRead), and the index of a linted file's own definitions
// (addBorrowedDocument) is then the one the read made already. The weak pointer tells a document still
// alive from a new one at the address of a read the cache has since dropped. Guarded by cacheMutex().
struct IndexOfRead {
    std::weak_ptr<const Document> document;
    std::shared_ptr<const DocumentIndex> index;
};
std::unordered_map<const Document*, IndexOfRead>& indexesOfReads() {
    static std::unordered_map<const Document*, IndexOfRead> indexes;
    return indexes;
}

std::shared_ptr<const DocumentIndex> indexOfRead(const Document& document) {
    std::lock_guard<std::mutex> lock(cacheMutex());
    auto found = indexesOfReads().find(&document);
    if (found == indexesOfReads().end()) return nullptr;
    if (found->second.document.lock().get() == &document) return found->second.index;
    indexesOfReads().erase(found);
    return nullptr;
}

std::map<std::string, CachedRead>& cache() {
    static std::map<std::string, CachedRead> entries;
    return entries;
}

// A file's size and modification time, from one stat (the cache checks them for every file of every set).
struct FileStamp {
    std::uintmax_t size = 0;
    std::int64_t modified = 0;
};
std::optional<FileStamp> stampOf(const std::filesystem::path& file) {
    struct stat st;
    if (::stat(file.c_str(), &st) != 0) return std::nullopt;
    return FileStamp{static_cast<std::uintmax_t>(st.st_size),
                     static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec};
}

bool fresh(const CachedRead& entry, std::uintmax_t size, std::int64_t modified, const ReadLimits& limits) {
    return entry.read.valid() && entry.size == size && entry.modified == modified &&
           entry.maxFileBytes == limits.maxFileBytes && entry.maxElementDepth == limits.maxElementDepth;
}

LibraryRead readLibraryFile(const std::filesystem::path& file, const ReadLimits& limits) {
    std::optional<FileStamp> stamp = stampOf(file);
    if (!stamp) return readFile(file, limits);
    auto [size, modified] = *stamp;
    std::promise<LibraryRead> reading;
    std::shared_future<LibraryRead> known;
    {
        std::lock_guard<std::mutex> lock(cacheMutex());
        CachedRead& entry = cache()[file.string()];
        if (fresh(entry, size, modified, limits))
            known = entry.read;
        else
            entry = CachedRead{size, modified, limits.maxFileBytes, limits.maxElementDepth, reading.get_future().share()};
    }
    // Outside the lock: the read may still be in progress on another thread.
    if (known.valid()) return known.get();
    LibraryRead result;
    try {
        result = readFile(file, limits);
    } catch (...) {
        // (Out of memory.) Whoever waits for this read gets the exception; the next asker reads again.
        reading.set_exception(std::current_exception());
        std::lock_guard<std::mutex> lock(cacheMutex());
        cache().erase(file.string());
        throw;
    }
    if (result.read.document && result.index) {
        std::lock_guard<std::mutex> lock(cacheMutex());
        // Reads that are gone (replaced in the cache when their file changed) give their indexes back, so a
        // long-lived process re-reading edited libraries keeps one index per live read.
        for (auto it = indexesOfReads().begin(); it != indexesOfReads().end();)
            it = it->second.document.expired() ? indexesOfReads().erase(it) : std::next(it);
        indexesOfReads()[result.read.document.get()] = {result.read.document, result.index};
    }
    reading.set_value(result);
    return result;
}

}  // namespace

std::optional<SharedRead> sharedLibraryRead(const std::filesystem::path& file, const ReadLimits& limits) {
    std::optional<FileStamp> stamp = stampOf(file);
    if (!stamp) return std::nullopt;
    auto [size, modified] = *stamp;
    std::shared_future<LibraryRead> known;
    {
        std::lock_guard<std::mutex> lock(cacheMutex());
        auto found = cache().find(file.string());
        if (found == cache().end() || !fresh(found->second, size, modified, limits)) return std::nullopt;
        known = found->second.read;
    }
    return known.get().read;
}

LibrarySet::LibrarySet(LibraryOptions options) : options_(std::move(options)) {}

void LibrarySet::report(Severity severity, std::string code, std::string message, SourceLocation where,
                        std::vector<Diagnostic::Related> related) {
    diagnostics_.push_back(
        Diagnostic{severity, std::move(code), std::move(message), std::move(where), std::move(related)});
}

bool LibrarySet::addRoot(const std::filesystem::path& directory) {
    std::error_code ec;
    // An archive, or a folder inside one ("pkg.zip!/mylib": the library folder of a file linted there).
    std::optional<ArchiveMemberPath> inside = splitArchiveMemberPath(directory);
    std::filesystem::path archivePath = inside ? inside->archive : directory;
    if (isArchivePath(archivePath) && std::filesystem::is_regular_file(archivePath, ec)) {
        Diagnostics refused;
        std::optional<FileTree> archive = FileTree::open(archivePath, refused);
        for (Diagnostic& d : refused) {
            d.code = "library/archive";
            d.message = "library archive refused: " + d.message;
            diagnostics_.push_back(std::move(d));
        }
        if (!archive) return false;
        roots_.push_back(directory);
        const std::string below = inside && !inside->entry.empty() ? inside->entry + "/" : std::string();
        for (const std::string& name : archive->files()) {
            if (std::filesystem::path(name).extension() != ".mtlx" || name.compare(0, below.size(), below) != 0) continue;
            std::vector<std::filesystem::path> chain;
            loadFile(archive->displayPath(name), directory, {}, chain, &*archive);
        }
        return true;
    }
    if (!std::filesystem::is_directory(directory, ec)) {
        SourceLocation where;
        where.file = std::make_shared<const std::string>(directory.string());
        report(Severity::Error, "library/missing-root", "library root '" + directory.string() + "' is not a folder",
               where);
        return false;
    }
    roots_.push_back(directory);
    options_.searchPath.addLibraryRoot(directory);

    std::vector<std::filesystem::path> found;
    std::filesystem::recursive_directory_iterator it(
        directory, std::filesystem::directory_options::follow_directory_symlink, ec);
    for (; !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        std::error_code fileEc;
        if (it->path().extension() == ".mtlx" && it->is_regular_file(fileEc)) found.push_back(it->path());
    }
    if (ec) {
        SourceLocation where;
        where.file = std::make_shared<const std::string>(directory.string());
        report(Severity::Error, "library/scan", "cannot scan library root: " + ec.message(), where);
    }
    std::sort(found.begin(), found.end());
    for (const std::filesystem::path& file : found) {
        std::vector<std::filesystem::path> chain;
        loadFile(file, directory, {}, chain);
    }
    return true;
}

bool LibrarySet::addFile(const std::filesystem::path& file) {
    std::size_t before = files_.size();
    std::vector<std::filesystem::path> chain;
    loadFile(file, {}, {}, chain);
    return files_.size() > before || loaded_.count(canonicalPath(file)) != 0;
}

void LibrarySet::addDocument(const Document& document) {
    documents_.push_back(std::make_shared<const Document>(document));
    addIndexedDocument(*documents_.back(), indexDocument(*documents_.back()));
}

void LibrarySet::addBorrowedDocument(const Document& document) {
    std::shared_ptr<const DocumentIndex> index = indexOfRead(document);
    addIndexedDocument(document, index ? std::move(index) : indexDocument(document));
}

void LibrarySet::addIndexedDocument(const Document& doc, std::shared_ptr<const DocumentIndex> index) {
    auto entry = std::make_unique<LibraryFile>();
    entry->path = doc.path();
    const LibraryFile* libraryFile = entry.get();
    files_.push_back(std::move(entry));
    if (!doc.root.children.empty())
        ranges_.push_back({doc.root.children.data(), doc.root.children.data() + doc.root.children.size(), libraryFile});
    for (std::size_t i = 0; i < index->entries.size(); ++i) indexEntry(*index, i);
    indexes_.push_back(std::move(index));
}

void LibrarySet::loadFile(const std::filesystem::path& file, const std::filesystem::path& root,
                          const SourceLocation& includedAt, std::vector<std::filesystem::path>& chain,
                          const FileTree* archive, const std::vector<std::string>& includers) {
    // (An archive's entry, "pkg.zip!/x", is canonical as the archive's folder is, as findFile asks.)
    std::filesystem::path canonical = canonicalPath(file);
    if (loaded_.count(canonical)) return;  // each file once: a later scan or include finds it taken

    LibraryRead libraryRead = archive ? readArchiveFile(*archive, file, options_.limits) : readLibraryFile(file, options_.limits);
    SharedRead& read = libraryRead.read;
    for (Diagnostic& d : read.diagnostics) {
        if (includedAt.known()) d.related.push_back({"included from here", includedAt});
        diagnostics_.push_back(std::move(d));
    }
    if (!read.document) return;
    // What a legacy file includes takes that file's upgrade too: MaterialX reads the included file (upgrading
    // it from its own version), imports it and then upgrades the including document from its version, the
    // imported elements with it. So the included file is upgraded once more from each legacy includer's
    // version, the innermost first. (A copy: the shared read is the file as it means on its own.)
    if (!includers.empty()) {
        Document upgraded = *read.document;
        for (auto version = includers.rbegin(); version != includers.rend(); ++version) {
            upgraded.root.setAttribute("version", *version);
            upgradeDocument(upgraded);
        }
        read.document = std::make_shared<const Document>(std::move(upgraded));
        libraryRead.index = indexDocument(*read.document);
    }
    std::vector<std::string> legacy = includers;  // for this file's own includes
    if (!read.upgradedFrom.empty()) legacy.push_back(read.upgradedFrom);

    auto entry = std::make_unique<LibraryFile>();
    entry->path = file;
    entry->root = root;
    entry->includedAt = includedAt;
    entry->document = read.document.get();
    const LibraryFile* libraryFile = entry.get();
    files_.push_back(std::move(entry));
    loaded_[canonical] = libraryFile;
    documents_.push_back(std::move(read.document));
    const Document& doc = *documents_.back();
    const DocumentIndex& index = *libraryRead.index;
    indexes_.push_back(std::move(libraryRead.index));
    if (!doc.root.children.empty())
        ranges_.push_back({doc.root.children.data(), doc.root.children.data() + doc.root.children.size(), libraryFile});

    // Elements are indexed in document order, an included file's at the point of its include; the index
    // lists the same elements in the same order, includes left out.
    std::size_t next = 0;
    std::filesystem::path here = file.parent_path();
    chain.push_back(canonical);
    for (const Element& child : doc.root.children) {
        if (!child.isElement()) continue;
        if (!isIncludeElement(child, doc.xincludePrefix)) {
            indexEntry(index, next++);
            // (Over the children directly: a list of them per element was a noticeable part of a cold start.)
            for (const Element& nested : child.children)
                if (nested.isElement() && isIncludeElement(nested, doc.xincludePrefix))
                    report(Severity::Warning, "library/nested-include",
                           "an XInclude inside <" + child.category +
                               "> is not followed in a library; only top-level includes add definitions",
                           nested.location);
            continue;
        }
        std::string href(child.attribute("href"));
        if (href.empty()) {
            report(Severity::Error, "xinclude/missing-href", "<" + child.category + "> has no href attribute",
                   child.location);
            continue;
        }
        std::optional<std::filesystem::path> target;
        const FileTree* targetArchive = nullptr;
        if (archive) {
            // Beside the including entry, inside the archive, before the search path.
            std::filesystem::path beside = (here / href).lexically_normal();
            std::optional<ArchiveMemberPath> member = splitArchiveMemberPath(beside);
            if (member && archive->isFile(member->entry)) {
                target = beside;
                targetArchive = archive;
            }
        }
        if (!target) target = options_.searchPath.find(href, &here);
        if (!target) {
            report(Severity::Error, "xinclude/unresolved",
                   "cannot find included file '" + href + "' (looked beside '" + here.string() +
                       "', then in the search path)",
                   child.location);
            continue;
        }
        std::filesystem::path targetCanonical = canonicalPath(*target);
        if (std::find(chain.begin(), chain.end(), targetCanonical) != chain.end()) {
            // Harmless for loading (the file is taken once already) but a sign of a tangled library.
            report(Severity::Warning, "xinclude/cycle",
                   "'" + href + "' is already being loaded: the library's includes form a cycle", child.location);
            continue;
        }
        loadFile(*target, root, child.location, chain, targetArchive, legacy);
    }
    chain.pop_back();
}

void LibrarySet::indexEntry(const DocumentIndex& index, std::size_t entryIndex) {
    const DocumentIndex::Entry& entry = index.entries[entryIndex];
    const Element& element = *entry.element;
    std::string_view name = entry.name;
    if (!name.empty()) {
        auto [it, inserted] = byName_.emplace(name, Named{&element, entry.nodedef, entry.implementation});
        if (!inserted) {
            const Element* winner = it->second.element;
            duplicates_.push_back({std::string(name), winner->category, element.category, winner->location, element.location});
            report(Severity::Warning, "library/duplicate-definition",
                   "<" + element.category + " name=\"" + std::string(name) + "\"> is defined again; the first "
                   "definition is kept and this one ignored",
                   element.location, {{"first defined here", winner->location}});
            return;
        }
    }
    ordered_.push_back(&element);
    if (!last_.category || last_.category->front()->category != element.category)
        last_.category = &byCategory_[element.category];
    last_.category->push_back(&element);

    if (entry.typeDef) {
        types_.add(*entry.typeDef);
    } else if (const NodeDef* nd = entry.nodedef) {
        if (!last_.node || last_.node->front()->node != nd->node) last_.node = &nodeDefsByCategory_[nd->node];
        last_.node->push_back(nd);
        nodeDefs_.push_back(nd);
    } else if (const ImplementationDef* impl = entry.implementation) {
        if (!impl->nodedef.empty()) implementationsByNodeDef_[impl->nodedef].push_back(impl);
    } else if (entry.targetDef) {
        targetInherit_[std::string(name)] = std::string(entry.targetInherit);
    }
}

std::vector<const LibraryFile*> LibrarySet::files() const {
    std::vector<const LibraryFile*> out;
    for (const auto& f : files_) out.push_back(f.get());
    return out;
}

const LibraryFile* LibrarySet::findFile(const std::filesystem::path& file) const {
    auto found = loaded_.find(canonicalPath(file));
    return found == loaded_.end() ? nullptr : found->second;
}

const Element* LibrarySet::element(std::string_view name) const {
    auto it = byName_.find(name);
    return it == byName_.end() ? nullptr : it->second.element;
}

std::vector<const Element*> LibrarySet::elements(std::string_view category) const {
    auto found = byCategory_.find(category);
    return found == byCategory_.end() ? std::vector<const Element*>{} : found->second;
}

const LibraryFile* LibrarySet::fileOf(const Element* element) const {
    // (std::less: pointers into different documents are compared, which the built-in < leaves unspecified.)
    std::less<const Element*> before;
    for (const ElementRange& range : ranges_)
        if (!before(element, range.begin) && before(element, range.end)) return range.file;
    return nullptr;
}

bool isLibraryRoot(const std::filesystem::path& path) {
    std::error_code ec;
    return std::filesystem::is_directory(path, ec) || (isArchivePath(path) && std::filesystem::is_regular_file(path, ec));
}

std::vector<std::filesystem::path> libraryRoots(const LibraryRootOptions& options) {
    // --library folders come first: the first definition of a name wins, so a studio's folder can replace
    // an embedded definition as well as add new ones.
    std::vector<std::filesystem::path> roots = options.extraRoots;
    if (options.useDefaultLibraries)
        if (std::optional<std::filesystem::path> embedded = embeddedLibraryRoot()) roots.push_back(*embedded);
    return roots;
}

LibrarySet loadLibraries(const LibraryRootOptions& rootOptions, LibraryOptions options) {
    LibrarySet set(std::move(options));
    if (rootOptions.useDefaultLibraries) {
        // Without them almost every node is unknown; say so once rather than letting each lookup fail.
        if (LibraryRootSearch search = findEmbeddedLibraryRoot(); !search.root)
            set.addDiagnostic({Severity::Error, "library/no-embedded-root", librariesNotFoundMessage(search), {}, {}});
    }
    for (const std::filesystem::path& root : libraryRoots(rootOptions)) set.addRoot(root);
    return set;
}

}  // namespace mxkit
