// spec/duplicate-definition: a definition that another file of the document or of the libraries also makes.
#include <filesystem>
#include <map>
#include <set>

#include "mxkit/lint/context.h"
#include "mxkit/resolve/canonical_path.h"

namespace mxkit::lint {
namespace {

// Canonical file names, each worked out once per check: the library set's duplicates name the same few
// files hundreds of times (canonicalPath remembers the resolving; this saves building the strings again).
class CanonicalNames {
public:
    const std::string& operator()(const std::string& path) {
        auto it = known_.find(path);
        if (it != known_.end()) return it->second;
        return known_.emplace(path, canonicalPath(path).string()).first->second;
    }

private:
    std::map<std::string, std::string> known_;
};

void check(const LintContext& context, Findings& findings) {
    CanonicalNames canonical;
    auto sameElement = [&](const SourceLocation& a, const SourceLocation& b) {
        return a.line == b.line && a.column == b.column && canonical(a.path()) == canonical(b.path());
    };
    const Element& root = context.document->root;
    const std::string own = canonical(context.raw ? context.raw->path() : context.file.string());
    std::map<std::string_view, const Element*> first;
    for (const Element& e : root.children) {
        if (!e.isElement() || e.name().empty()) continue;
        // Between the file and what it includes: the first one in document order (includes expanded where
        // they stand) is the one MaterialX keeps.
        auto [it, inserted] = first.emplace(e.name(), &e);
        if (!inserted) {
            if (it->second->location.path() != e.location.path()) {
                const Element& later = e;
                const Element& earlier = *it->second;
                bool ownIsLater = canonical(later.location.path()) == own;
                const Element& here = ownIsLater ? later : earlier;
                const Element& there = ownIsLater ? earlier : later;
                findings.add(here, "'" + std::string(e.name()) + "' is defined twice: here and in " + there.location.str() +
                                       "; the one " + (ownIsLater ? "there" : "here") + " (first in include order) wins",
                             nullptr, {{"the other definition", there.location}});
            }
            continue;
        }
        // Between the document and the libraries: the document's wins for this document.
        const Element* library = context.libraries->element(e.name());
        if (!library || sameElement(library->location, e.location)) continue;
        if (canonical(library->location.path()) == canonical(e.location.path())) continue;
        findings.add(e, "'" + std::string(e.name()) + "' is also defined by the libraries (" + library->location.str() +
                            "); this document's " + e.category + " wins where it is loaded, the library's elsewhere",
                     nullptr, {{"the library's definition", library->location}});
    }
    // Within the library set, duplicates that involve this file: the first loaded wins.
    for (const DuplicateDefinition& d : context.libraries->duplicates()) {
        bool loserHere = canonical(d.loser.path()) == own;
        bool winnerHere = canonical(d.winner.path()) == own;
        if (!loserHere && !winnerHere) continue;
        if (loserHere && winnerHere) continue;  // siblings of one file: spec/duplicate-name
        SourceLocation here = loserHere ? d.loser : d.winner, there = loserHere ? d.winner : d.loser;
        findings.addAt(here, "'" + d.name + "' is also defined in " + there.str() + "; the library loads " +
                                 (loserHere ? "that one first, so it wins and this one is ignored"
                                            : "this one first, so it wins and that one is ignored"),
                       d.name, {{"the other definition", there}});
    }
}

const RuleRegistration registration{{
    "spec/duplicate-definition", Severity::Warning,
    "A definition is made twice, in different files",
    "Reports a top-level element (nodedef, nodegraph, typedef, implementation, ...) whose name another file "
    "also defines: a file the document includes, the loaded libraries, or another file of the same library. "
    "The message says which definition wins: between a file and its includes, the first in document order; "
    "within a library set, the first file loaded (sorted path order, --library folders before the embedded "
    "libraries); between a document and the libraries, the document's.",
    "Only one of the definitions is used and which one depends on load order, so edits to the other have "
    "no effect, and two tools loading the files differently disagree.",
    R"xml(<xi:include href="defs.mtlx"/>  <!-- defines ND_foo -->
<nodedef name="ND_foo" node="foo"><output name="out" type="float"/></nodedef>)xml",
    "Keep one definition and remove or rename the other (a new version gets its own name and a version "
    "attribute).",
    check}};

}  // namespace
}  // namespace mxkit::lint
