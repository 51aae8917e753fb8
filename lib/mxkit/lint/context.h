#pragma once
// What a rule's check function sees: one linted file, read raw and loaded with its XIncludes, the
// definitions it is checked against, and where its findings go.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <typeinfo>
#include <unordered_map>
#include <vector>

#include "mxkit/library/library.h"
#include "mxkit/lint/rule.h"
#include "mxkit/model/types.h"
#include "mxkit/resolve/loader.h"
#include "mxkit/resolve/search_path.h"
#include "mxkit/semantics/resolution.h"

namespace mxkit::lint {

struct LintConfig;
struct PackageContext;

// The library a file belongs to: the nearest folder at or above it that holds a *_defs.mtlx file, or that
// is one of MaterialX's library folders (libraries/stdlib, libraries/bxdf, ...).
struct LibraryContext {
    std::filesystem::path folder;  // empty when the file is in no library
    std::string name;              // the folder's name ("stdlib", "studiolib")
};
// What findLibraryContext has worked out, for a run over many files that asks the same folders again.
// (Hashed strings: comparing filesystem::paths goes component by component, and a map of them cost more
// than the rest of a cached answer.)
struct LibraryContextCache {
    // Folders already looked at, by absolute, lexically normal path, with the library each belongs to
    // (its folder absolute and lexically normal too): each answer costs a listing of the folder and of its
    // ancestors.
    std::unordered_map<std::string, LibraryContext> folders;
    // A file's folder as the file spells it, with its library folder spelled the same way.
    std::unordered_map<std::string, std::filesystem::path> spellings;
};
LibraryContext findLibraryContext(const std::filesystem::path& file, LibraryContextCache* cache = nullptr);

// A finding: a diagnostic whose code is the rule id, and the name path of the element it is about.
struct Finding {
    Diagnostic diagnostic;
    std::string element;  // "ND_foo", "NG_bar/node1"; empty when about the file as a whole
    // A safe fix, when the rule knows one: the top-level element is to be renamed to this (the naming
    // rules; mxlint --fix applies it and updates the references, lint/fix.h).
    std::string renameTo;
};

// The name path of an element of `root`'s tree ("NG_bar/node1"); unnamed elements appear as their category.
std::string elementPath(const std::vector<const Element*>& ancestry);

// The name paths of the elements of the linted documents, worked out when a finding asks for one: most
// elements never need theirs, and building every path up front was a noticeable part of a corpus run.
class ElementPaths {
public:
    void addRoot(const Element& root) { roots_.push_back(&root); }
    // Empty when the element is not below one of the roots.
    std::string pathOf(const Element& element) const;

private:
    std::vector<const Element*> roots_;
    mutable bool indexed_ = false;
    mutable std::unordered_map<const Element*, const Element*> parents_;  // a top-level element's is null
};

class Findings {
public:
    explicit Findings(const Rule& rule) : rule_(&rule) {}
    // A finding about an element; its location is the element's unless `where` is given.
    void add(const Element& element, std::string message, const SourceLocation* where = nullptr,
             std::vector<Diagnostic::Related> related = {});
    // A finding about no particular element (or one in another file).
    void addAt(SourceLocation where, std::string message, std::string elementPath = {},
               std::vector<Diagnostic::Related> related = {});
    // Element paths are known for every element of the linted documents (LintContext fills them in).
    void setPaths(const ElementPaths* paths) { paths_ = paths; }
    std::vector<Finding>& items() { return items_; }

private:
    const Rule* rule_;
    const ElementPaths* paths_ = nullptr;
    std::vector<Finding> items_;
};

// A document's own definitions in front of the libraries': how names resolve for the linted file. Nodes
// resolve as every tool resolves them (semantics/resolution.h); the answers are kept while the file is linted.
class Definitions {
public:
    Definitions(const LibrarySet& libraries, const Document* document);
    const LibrarySet& libraries() const { return definitions_.libraries(); }
    const LibrarySet& own() const { return definitions_.own(); }
    const TypeTable& types() const { return types_; }
    bool knownType(std::string_view type) const;
    // Nodedefs for a node category, the document's first.
    const std::vector<const NodeDef*>& nodeDefsFor(std::string_view category) const;
    const NodeDef* nodeDef(std::string_view name) const;
    NodeDefResolution resolveNodeDef(const Element& node) const;
    // The namespace in force at a node of the linted document: its own, its graph's, else the root's.
    std::string_view namespaceAt(const Element& node) const;
    // The implementation of a nodedef for a target (DocumentDefinitions::implementationFor).
    const ImplementationDef* implementationFor(std::string_view nodedefName, std::string_view target) const {
        return definitions_.implementationFor(nodedefName, target);
    }
    // The nodedef a nodegraph implements: its nodedef attribute, else an <implementation nodegraph=...>.
    const NodeDef* nodeDefOfGraph(const Element& graph) const;
    const std::vector<PortDef>& allInputs(const NodeDef& nodedef) const;
    std::vector<PortDef> allOutputs(const NodeDef& nodedef) const;
    // Any top-level element of that name, the document's first.
    const Element* element(std::string_view name) const;
    const std::vector<const Element*>& elements(std::string_view category) const;

private:
    // Indexes the document in place: a Definitions lives shorter than its document.
    DocumentDefinitions definitions_;
    const Document* document_;  // null when the file could not be read
    TypeTable types_;
    // Several rules ask the same questions of every node; the answers do not change while a file is linted.
    mutable std::unordered_map<const Element*, NodeDefResolution> resolved_;
    mutable std::unordered_map<const NodeDef*, std::vector<PortDef>> allInputs_;
    mutable std::optional<std::unordered_map<const Element*, std::string_view>> graphNamespaces_;
    mutable std::map<std::string, std::vector<const NodeDef*>, std::less<>> nodeDefsFor_;
    mutable std::map<std::string, std::vector<const Element*>, std::less<>> elements_;
    // The implementations naming each nodegraph (nodegraph= attribute), in elements("implementation")
    // order; built on the first nodeDefOfGraph.
    mutable std::optional<std::unordered_map<std::string_view, std::vector<const Element*>>> graphImplementations_;
};

struct LintContext {
    std::filesystem::path file;         // as given (or found below a given folder)
    // What loading gave: its diagnostics and files. Its document is absent when the file could not be read
    // or was taken from its library set's read (sharedLibraryRead); rules use `document`.
    const LoadResult* loaded = nullptr;
    const Document* document = nullptr;   // the file as loaded, or null when it could not be read
    const Document* raw = nullptr;        // the file alone, XIncludes not expanded; null when unreadable
    const LibrarySet* libraries = nullptr;
    const Definitions* definitions = nullptr;  // null when document is
    LibraryContext library;
    const SearchPath* searchPath = nullptr;
    const LintConfig* config = nullptr;
    std::vector<std::string> targets;   // --target and the configuration's targets
    // The version the file was written in, when it is older than 1.39 and was upgraded on reading
    // (io/upgrade.h): every rule then sees the 1.39 document MaterialX reads (spec/legacy-version).
    std::string upgradedFrom;
    // The document is older than 1.39 in a version no upgrade starts from (before 1.22, 1.27 - 1.33): the
    // rules that check it against the 1.39 definitions skip it (spec/legacy-version).
    bool legacy = false;
    // The name paths of the elements of `document` and `raw`.
    const ElementPaths* paths = nullptr;
    // Set only in the package pass (Linter::lintPackage), which runs the package/ rules once per package
    // folder; null while linting a file, so those rules do nothing there. mxkit/lint/package.h.
    const PackageContext* package = nullptr;

    // What several rules derive from the file and share, built by the first rule that asks (a default-made
    // T it then fills) and kept while the file is linted: spec::NodeIndex, the nodes of each graph by
    // name. The rules of one file run one after another, so no rule sees another's half-built T.
    template <typename T>
    T& shared() const {
        std::shared_ptr<void>& slot = shared_[std::type_index(typeid(T))];
        if (!slot) slot = std::make_shared<T>();
        return *static_cast<T*>(slot.get());
    }

private:
    mutable std::map<std::type_index, std::shared_ptr<void>> shared_;
};

// Calls `visit(element, ancestry)` for every element below `root` (comments and text skipped), depth first;
// ancestry holds the element's ancestors below the root, nearest last, without the element itself.
template <typename Visit>
void forEachElement(const Element& root, Visit&& visit) {
    std::vector<const Element*> ancestry;
    struct Walker {
        Visit& visit;
        std::vector<const Element*>& ancestry;
        void walk(const Element& parent) {
            for (const Element& child : parent.children) {
                if (!child.isElement()) continue;
                visit(child, ancestry);
                ancestry.push_back(&child);
                walk(child);
                ancestry.pop_back();
            }
        }
    };
    Walker{visit, ancestry}.walk(root);
}

}  // namespace mxkit::lint
