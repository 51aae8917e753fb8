#pragma once
// Node libraries: the definitions (typedefs, nodedefs, nodegraphs, implementations, targetdefs, ...) that
// documents use without including them, loaded from library root folders and indexed for lookup.
//
// Loading (docs/library-loading.md):
//  * Roots are loaded in the order they are added. libraryRoots() gives the order the tools use: each
//    --library folder in the order given, then the embedded root (unless --no-default-libraries), so that a
//    --library folder replaces embedded definitions of the same name.
//  * Within a root, every .mtlx file below it is taken in sorted path order (MaterialX scans folders too;
//    sorting makes the result independent of the file system). When a file XIncludes another, the included
//    file is loaded at the point of the include, before the rest of the including file.
//  * Every file is read exactly once across the whole set: a file that a scan finds and another file
//    includes (stdlib_ng.mtlx, included by stdlib_defs.mtlx) is taken once, wherever it is met first.
//  * First loaded wins: when two top-level elements share a name (in any file of the set, in any category),
//    the one loaded first is indexed and the later one is recorded in duplicates() with both locations.
//    This is also what MaterialX's Document::importLibrary does (it skips names already present).
//  * Problems (unreadable files, unresolved includes, missing roots) become diagnostics; nothing throws.

#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mxkit/io/reader.h"
#include "mxkit/model/diagnostic.h"
#include "mxkit/model/document.h"
#include "mxkit/model/types.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit {

// One .mtlx file of a library set.
struct LibraryFile {
    std::filesystem::path path;       // as found (scan) or resolved (include)
    std::filesystem::path root;       // the root whose loading reached it; empty for addFile()
    SourceLocation includedAt;        // where it was first included from; unknown when a scan found it first
    const Document* document = nullptr;  // the file as read, owned by the set; null for addDocument()
};

struct DocumentIndex;  // document_index.h
class FileTree;       // archive/file_tree.h

// NodeDef and ImplementationDef records belong to the document they were read from and are shared by every
// set that loads it (document_index.h); LibrarySet::fileOf(record.element) gives the file in a set.

// An input, token or output of a nodedef.
struct PortDef {
    std::string name;
    std::string type;
    const Element* element = nullptr;
};

struct NodeDef {
    const Element* element = nullptr;
    std::string name;      // qualified by the file's namespace when it declares one ("ns:ND_x")
    std::string node;      // the node category it defines, qualified the same way
    std::string type;      // its own outputs' type, or "multioutput" when several (see outputType())
    std::string version;   // empty when unversioned
    bool isDefaultVersion = false;
    std::string inherit;   // the nodedef it inherits from (qualified), empty when none
    std::string target;    // the target(s) it is restricted to, empty for all
    std::vector<PortDef> inputs;   // its own <input> and <token> children, in order (not inherited ones)
    std::vector<PortDef> outputs;  // its own outputs; a legacy nodedef with only a type gets one "out"
};

// An <implementation> element, or a <nodegraph> with a nodedef attribute.
struct ImplementationDef {
    enum class Kind { Implementation, NodeGraph };
    Kind kind = Kind::Implementation;
    const Element* element = nullptr;
    std::string name;
    std::string nodedef;  // qualified
    std::string target;   // comma-separated targets, empty for all
};

// A later top-level element whose name was already taken; the winner stays indexed.
struct DuplicateDefinition {
    std::string name;
    std::string winnerCategory, loserCategory;
    SourceLocation winner, loser;
};

// The outcome of finding the nodedef of a node instance.
struct NodeDefResolution {
    enum class Via {
        None,       // no nodedef found (see message)
        Explicit,   // the instance's nodedef= attribute
        Signature,  // category, output type and the types of the inputs the instance sets
    };
    const NodeDef* nodedef = nullptr;
    Via via = Via::None;
    std::string message;  // why nothing was found
};

struct LibraryOptions {
    // Used for XIncludes a library file makes that are not beside it; every added root is appended.
    SearchPath searchPath;
    ReadLimits limits;
};

class LibrarySet {
public:
    explicit LibrarySet(LibraryOptions options = {});
    LibrarySet(const LibrarySet&) = delete;  // the indexes point into the set's own documents
    LibrarySet& operator=(const LibrarySet&) = delete;
    LibrarySet(LibrarySet&&) = default;
    LibrarySet& operator=(LibrarySet&&) = default;

    // Loads every .mtlx file below `directory` (and what they include). False when it is not a folder.
    // An archive (.zip/.mtlz, archive/archive.h) is a root too: it is checked and read in memory, never
    // unpacked, its files named "<archive>!/<entry>" (archive/file_tree.h); a hostile archive is refused
    // (library/archive) whole. A folder inside an archive ("pkg.zip!/mylib") loads the entries below it.
    bool addRoot(const std::filesystem::path& directory);
    // Loads one file (and what it includes), e.g. a definitions file outside any root.
    bool addFile(const std::filesystem::path& file);
    // Indexes the definitions of a document already in memory (its XIncludes expanded or not: top-level
    // includes are skipped, not followed). The set keeps its own copy. This is how a document's own
    // nodedefs and nodegraphs are found alongside the libraries'.
    void addDocument(const Document& document);
    // The same without the copy, for a set that lives shorter than the document (the linter's per-file
    // definitions): the caller keeps `document` alive and unchanged for as long as the set.
    void addBorrowedDocument(const Document& document);

    const std::vector<std::filesystem::path>& roots() const { return roots_; }
    std::vector<const LibraryFile*> files() const;
    // The file of the set at that path (however spelled: compared canonically), or null.
    const LibraryFile* findFile(const std::filesystem::path& file) const;
    const Diagnostics& diagnostics() const { return diagnostics_; }
    // For callers that find a problem about the set as a whole (loadLibraries: no embedded root).
    void addDiagnostic(Diagnostic diagnostic) { diagnostics_.push_back(std::move(diagnostic)); }
    const std::vector<DuplicateDefinition>& duplicates() const { return duplicates_; }

    // Any indexed top-level element by (qualified) name, and all of one category in load order.
    const Element* element(std::string_view name) const;
    std::vector<const Element*> elements(std::string_view category) const;
    // The file of the set a top-level element was read from; null for an element of no file of the set.
    const LibraryFile* fileOf(const Element* element) const;

    // The <typedef>s, in load order (built-in types are declared by stdlib's typedefs too).
    const std::vector<TypeDef>& typeDefs() const { return types_.all(); }
    const TypeDef* typeDef(std::string_view name) const { return types_.find(name); }
    // The same as a TypeTable, to parse values with or to put behind a document's own (its fallback).
    const TypeTable& types() const { return types_; }

    // Every indexed nodedef, in load order.
    const std::vector<const NodeDef*>& nodeDefs() const { return nodeDefs_; }
    const NodeDef* nodeDef(std::string_view name) const;
    // The record of one of this set's <nodedef> elements, under whatever name it was indexed (qualified by
    // the namespace in force at it); null for an element this set did not index as a nodedef.
    const NodeDef* nodeDefOf(const Element& element) const;
    // Nodedefs for a node category, in load order.
    std::vector<const NodeDef*> nodeDefsFor(std::string_view category) const;
    // Lets this set's nodedefs inherit from those of `bases` (a document's nodedef from a library's, as
    // MaterialX imports libraries into the document): a base this set does not define is looked up there,
    // by inheritChain, allInputs, allOutputs, outputType, findInput and so resolveNodeDef. `bases` outlives
    // this set.
    void inheritFrom(const LibrarySet* bases) { bases_ = bases; }
    // The nodedef and those it inherits from, nearest first; stops at a missing base or a cycle.
    std::vector<const NodeDef*> inheritChain(const NodeDef& nodedef) const;
    // The inputs (and tokens) of a nodedef including inherited ones; its own override a base's.
    std::vector<PortDef> allInputs(const NodeDef& nodedef) const;
    std::vector<PortDef> allOutputs(const NodeDef& nodedef) const;
    // The output type with inherited outputs counted: that of the single output, or "multioutput".
    std::string outputType(const NodeDef& nodedef) const;
    const PortDef* findInput(const NodeDef& nodedef, std::string_view inputName) const;

    // Finds the nodedef of a node instance, as MaterialX does: the nodedef= attribute when present; else
    // the first nodedef, in load order, for the instance's category whose output type equals the instance's
    // type ("multioutput" for several outputs), whose version fits (the instance's version= exactly, or
    // else an unversioned or isdefaultversion="true" nodedef) and that declares every input the instance
    // sets, each with the instance's type (its <token>s play no part). `target` restricts to nodedefs for
    // that target (or for all). Of one set: the tools resolve through semantics/resolution.h, which puts a
    // document's own definitions in front. `category`, when given, is matched in place of the node's own
    // (its name qualified by the namespace in force).
    NodeDefResolution resolveNodeDef(const Element& node, std::string_view target = {}, std::string_view category = {}) const;

    const ImplementationDef* implementation(std::string_view name) const;  // <implementation> or nodegraph
    const Element* nodeGraph(std::string_view name) const;
    // Every implementation and implementing nodegraph of a nodedef, in load order.
    std::vector<const ImplementationDef*> implementationsOf(std::string_view nodedefName) const;
    // The implementation of a nodedef for a target: one declared for the target itself, then for each
    // target it inherits from (nearest first), then one declared for all targets. Nothing when none fits.
    // An empty target takes the first implementation of any target.
    const ImplementationDef* implementationFor(std::string_view nodedefName, std::string_view target) const;

    // The target and the targets it inherits from through <targetdef inherit=...>, nearest first.
    std::vector<std::string> matchingTargets(std::string_view target) const;

private:
    // `archive`: the root is that archive, and `file` names one of its entries (its includes are looked
    // for in it first).
    // `includers` are the legacy versions of the files that include this one, outermost first.
    void loadFile(const std::filesystem::path& file, const std::filesystem::path& root,
                  const SourceLocation& includedAt, std::vector<std::filesystem::path>& chain,
                  const FileTree* archive = nullptr, const std::vector<std::string>& includers = {});
    // addDocument and addBorrowedDocument: a file of the set with no path of its own to load.
    void addIndexedDocument(const Document& document, std::shared_ptr<const DocumentIndex> index);
    // Files entry `entry` of `index` in the set's indexes, unless its name is taken.
    void indexEntry(const DocumentIndex& index, std::size_t entry);
    void report(Severity severity, std::string code, std::string message, SourceLocation where,
                std::vector<Diagnostic::Related> related = {});

    // The base a nodedef's inherit= names: this set's nodedef of that name, else `bases_`'s.
    const NodeDef* baseNodeDef(std::string_view name) const;

    LibraryOptions options_;
    const LibrarySet* bases_ = nullptr;
    // nodeDefOf's index, built on its first call: only the evaluator asks it, and a set can be shared by
    // threads. (Behind a pointer: a set is moved, a once_flag cannot be.)
    struct NodeDefsByElement {
        std::once_flag built;
        std::unordered_map<const Element*, const NodeDef*> map;
    };
    std::unique_ptr<NodeDefsByElement> nodeDefsByElement_ = std::make_unique<NodeDefsByElement>();
    std::vector<std::filesystem::path> roots_;
    std::vector<std::unique_ptr<LibraryFile>> files_;
    // Shared: a library file read for one set is the same immutable model in every later set, with the
    // same index of its definitions (library.cpp, document_index.h).
    std::vector<std::shared_ptr<const Document>> documents_;
    std::vector<std::shared_ptr<const DocumentIndex>> indexes_;
    // The top-level elements of each file lie together in its document (root.children); fileOf looks the
    // element up by address among these, instead of keeping an entry per element.
    struct ElementRange {
        const Element* begin;
        const Element* end;
        const LibraryFile* file;
    };
    std::vector<ElementRange> ranges_;
    std::map<std::filesystem::path, const LibraryFile*> loaded_;  // by canonical path
    Diagnostics diagnostics_;
    std::vector<DuplicateDefinition> duplicates_;

    // The indexes' keys view strings that live as long as the set: names in the (immutable) documents and
    // in their indexes. Building string keys for every set was a large part of loading the libraries again
    // per library set. Hashed: rules look names up hundreds of thousands of times in a corpus run, and
    // nothing iterates them.
    // One entry per name: the element and, when it is one, its nodedef or implementation record.
    struct Named {
        const Element* element = nullptr;
        const NodeDef* nodedef = nullptr;
        const ImplementationDef* implementation = nullptr;
    };
    std::unordered_map<std::string_view, Named> byName_;
    std::vector<const Element*> ordered_;  // every indexed element, load order
    std::unordered_map<std::string_view, std::vector<const Element*>> byCategory_;  // likewise, per category
    TypeTable types_;
    std::vector<const NodeDef*> nodeDefs_;
    std::unordered_map<std::string_view, std::vector<const NodeDef*>> nodeDefsByCategory_;
    // The lists the last element and nodedef went to: a file's elements come in runs of one category, its
    // nodedefs in runs of one node, and the next one of the run needs no hashing. They point into the maps
    // above, so a move hands them over and leaves the moved-from set without them.
    struct LastLists {
        std::vector<const Element*>* category = nullptr;
        std::vector<const NodeDef*>* node = nullptr;
        LastLists() = default;
        LastLists(LastLists&& other) noexcept
            : category(std::exchange(other.category, nullptr)), node(std::exchange(other.node, nullptr)) {}
        LastLists& operator=(LastLists&& other) noexcept {
            category = std::exchange(other.category, nullptr);
            node = std::exchange(other.node, nullptr);
            return *this;
        }
    };
    LastLists last_;
    std::unordered_map<std::string_view, std::vector<const ImplementationDef*>> implementationsByNodeDef_;
    std::map<std::string, std::string, std::less<>> targetInherit_;
};

// A library file as this process read it, shared: library sets keep each file they read in a process-wide
// cache (library.cpp), and every later set uses that read instead of parsing the file again.
struct SharedRead {
    std::shared_ptr<const Document> document;  // null when the file could not be read
    Diagnostics diagnostics;
    // A legacy file is read upgraded to 1.39, as every document is (io/upgrade.h): the version it was
    // written for, empty when it needed no upgrade.
    std::string upgradedFrom;
};
// The cached read of `file` (spelled as the set spelled it) with these limits, while the file keeps its
// size and modification time; nothing when no library set has read it. The linter lints a library's own
// files from it rather than reading them once more.
std::optional<SharedRead> sharedLibraryRead(const std::filesystem::path& file, const ReadLimits& limits);

// Whether a path can be a library root (--library): a folder, or an archive file (.zip/.mtlz).
bool isLibraryRoot(const std::filesystem::path& path);

// The library roots a tool loads, in order: the embedded root (embeddedLibraryRoot()) unless
// `useDefaultLibraries` is false (--no-default-libraries), then `extraRoots` (each --library DIR) in order.
// Since the first definition loaded wins, a --library folder cannot replace an embedded definition; its
// clashes are reported as duplicates.
struct LibraryRootOptions {
    bool useDefaultLibraries = true;
    std::vector<std::filesystem::path> extraRoots;
};
std::vector<std::filesystem::path> libraryRoots(const LibraryRootOptions& options);

// Loads libraryRoots(rootOptions) into one set.
LibrarySet loadLibraries(const LibraryRootOptions& rootOptions, LibraryOptions options = {});

}  // namespace mxkit
