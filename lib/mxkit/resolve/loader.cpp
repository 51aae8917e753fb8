#include "mxkit/resolve/loader.h"

#include "mxkit/resolve/canonical_path.h"
#include "mxkit/io/upgrade.h"

#include <algorithm>
#include <set>
#include <system_error>

namespace mxkit {

bool isIncludeElement(const Element& element, std::string_view xincludePrefix) {
    if (!element.isElement()) return false;
    const std::string& c = element.category;
    return c.size() == xincludePrefix.size() + 8 && c.compare(0, xincludePrefix.size(), xincludePrefix) == 0 &&
           c.compare(xincludePrefix.size(), 8, ":include") == 0;
}

std::optional<std::filesystem::path> findIncludedFile(std::string_view href, const std::string& documentPath,
                                                      const SearchPath& searchPath) {
    std::filesystem::path here = std::filesystem::path(documentPath).parent_path();
    return searchPath.find(std::filesystem::path(href), &here);
}

namespace {

class Expander {
public:
    Expander(const SearchPath& searchPath, const LoadOptions& options, LoadResult& result)
        : searchPath_(searchPath), options_(options), result_(result) {}

    struct Step {
        std::filesystem::path file;  // canonical path of a document in the include chain
        SourceLocation includedAt;   // where the previous document includes it (unknown for the top one)
    };

    void expand(Document& doc, std::vector<Step>& chain);
    std::set<std::filesystem::path> seen;

private:
    // Returns the children that replace the include element (empty when it contributes nothing).
    std::vector<Element> include(const Element& includeElement, const Document& from, std::vector<Step>& chain);

    void report(Severity severity, const char* code, std::string message, const SourceLocation& where,
                std::vector<Diagnostic::Related> related = {}) {
        result_.diagnostics.push_back(Diagnostic{severity, code, std::move(message), where, std::move(related)});
    }

    const SearchPath& searchPath_;
    const LoadOptions& options_;
    LoadResult& result_;
};

std::vector<Diagnostic::Related> chainNotes(const std::vector<Expander::Step>& chain) {
    std::vector<Diagnostic::Related> notes;
    for (std::size_t i = chain.size(); i-- > 1;)
        notes.push_back({"included from here", chain[i].includedAt});
    return notes;
}

std::vector<Element> Expander::include(const Element& inc, const Document& from, std::vector<Step>& chain) {
    std::string href(inc.attribute("href"));
    if (href.empty()) {
        report(Severity::Error, "xinclude/missing-href", "<" + inc.category + "> has no href attribute", inc.location,
               chainNotes(chain));
        return {};
    }
    std::filesystem::path here = std::filesystem::path(from.path()).parent_path();
    std::optional<std::filesystem::path> found = findIncludedFile(href, from.path(), searchPath_);
    if (options_.dropInclude)
        if (std::optional<DroppedInclude> dropped = options_.dropInclude(href, found)) {
            report(Severity::Note, dropped->code.c_str(), std::move(dropped->message), inc.location);
            return {};
        }
    if (!found) {
        report(Severity::Error, "xinclude/unresolved",
               "cannot find included file '" + href + "' (looked beside " +
                   (here.empty() ? std::string("the document") : "'" + here.string() + "'") +
                   ", then in the search path)",
               inc.location, chainNotes(chain));
        return {};
    }
    std::filesystem::path canonical = canonicalPath(*found);
    for (std::size_t i = 0; i < chain.size(); ++i) {
        if (chain[i].file != canonical) continue;
        std::string cycle;
        for (std::size_t k = i; k < chain.size(); ++k) cycle += chain[k].file.filename().string() + " -> ";
        cycle += canonical.filename().string();
        std::vector<Diagnostic::Related> notes;
        for (std::size_t k = i + 1; k < chain.size(); ++k)
            notes.push_back({"which includes " + chain[k].file.filename().string() + " here", chain[k].includedAt});
        report(Severity::Error, "xinclude/cycle",
               (i + 1 == chain.size() ? std::string("the document includes itself: ") : std::string("include cycle: ")) + cycle,
               inc.location, std::move(notes));
        return {};
    }
    if (seen.count(canonical)) {
        report(Severity::Note, "xinclude/repeated",
               "'" + href + "' is already included; its elements are taken once", inc.location);
        return {};
    }
    if (chain.size() > options_.maxIncludeDepth) {
        report(Severity::Error, "xinclude/too-deep",
               "XIncludes nest deeper than " + std::to_string(options_.maxIncludeDepth) + " files (mxkit's limit)",
               inc.location, chainNotes(chain));
        return {};
    }
    seen.insert(canonical);
    result_.files.push_back(*found);

    ReadResult read = readDocumentFromFile(*found, options_.limits);
    for (Diagnostic& d : read.diagnostics) {
        d.related.push_back({"included from here", inc.location});
        result_.diagnostics.push_back(std::move(d));
    }
    if (!read.document) return {};
    Document& included = *read.document;
    for (Diagnostic& d : included.leniencies) result_.document->leniencies.push_back(d);

    chain.push_back({canonical, inc.location});
    expand(included, chain);
    chain.pop_back();
    // Each file is upgraded from its own version once its own includes are in it, as MaterialX reads an
    // included file: what that file includes takes its steps too.
    upgradeDocument(included);

    std::vector<Element> children = std::move(included.root.children);
    for (const char* attr : kIncludedRootAttributes) {
        const Attribute* rootAttr = included.root.findAttribute(attr);
        if (!rootAttr) continue;
        for (Element& child : children)
            if (child.isElement() && !child.hasAttribute(attr)) child.attributes.push_back(*rootAttr);
    }
    return children;
}

void Expander::expand(Document& doc, std::vector<Step>& chain) {
    std::vector<Element*> todo{&doc.root};
    while (!todo.empty()) {
        Element* e = todo.back();
        todo.pop_back();
        // Children that came from an included file were expanded with that file's XInclude prefix; scanning
        // them again with this document's prefix would take an element the included file does not call an
        // include (say xi:include where it binds inc:) for one.
        std::vector<bool> ownChild;
        for (std::size_t i = 0; i < e->children.size();) {
            if (!isIncludeElement(e->children[i], doc.xincludePrefix)) {
                ownChild.push_back(true);
                ++i;
                continue;
            }
            Element inc = std::move(e->children[i]);
            std::vector<Element> replacement = include(inc, doc, chain);
            e->children.erase(e->children.begin() + static_cast<std::ptrdiff_t>(i));
            e->children.insert(e->children.begin() + static_cast<std::ptrdiff_t>(i),
                               std::make_move_iterator(replacement.begin()),
                               std::make_move_iterator(replacement.end()));
            ownChild.insert(ownChild.end(), replacement.size(), false);
            i += replacement.size();
        }
        // Pointers are taken only after this element's children stop changing.
        for (std::size_t i = 0; i < e->children.size(); ++i) {
            Element& c = e->children[i];
            if (ownChild[i] && c.isElement() && !c.children.empty()) todo.push_back(&c);
        }
    }
}

}  // namespace

LoadResult expandIncludes(Document document, const SearchPath& searchPath, const LoadOptions& options) {
    LoadResult result;
    result.files.push_back(document.path());
    result.document = std::move(document);
    Expander expander(searchPath, options, result);
    std::filesystem::path top = canonicalPath(result.document->path());
    expander.seen.insert(top);
    std::vector<Expander::Step> chain{{top, {}}};
    expander.expand(*result.document, chain);
    // The whole document, included elements with it, from the document's version (MaterialX's
    // documentFromXml imports the includes, then upgrades the document).
    upgradeDocument(*result.document);
    return result;
}

LoadResult loadDocument(const std::filesystem::path& path, const SearchPath& searchPath, const LoadOptions& options) {
    ReadResult read = readDocumentFromFile(path, options.limits);
    if (!read.document) {
        LoadResult result;
        result.files.push_back(path);
        result.diagnostics = std::move(read.diagnostics);
        return result;
    }
    LoadResult result = expandIncludes(std::move(*read.document), searchPath, options);
    result.diagnostics.insert(result.diagnostics.begin(), read.diagnostics.begin(), read.diagnostics.end());
    return result;
}

}  // namespace mxkit
