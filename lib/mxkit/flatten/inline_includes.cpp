#include "mxkit/flatten/inline_includes.h"

#include <set>

#include "mxkit/library/core_libraries.h"
#include "mxkit/resolve/canonical_path.h"
#include "mxkit/resolve/loader.h"
#include "mxkit/semantics/upgrade.h"

namespace mxkit {

namespace fs = std::filesystem;

namespace {

constexpr const char* kHierarchicalAttributes[] = {"colorspace", "namespace", "fileprefix", "geomprefix"};

class Inliner {
public:
    Inliner(const SearchPath& searchPath, const InlineOptions& options, InlineResult& result)
        : searchPath_(searchPath), options_(options), result_(result) {}

    void expand(Element& container, const Document& doc, std::vector<fs::path>& chain);
    std::set<fs::path> seen;

private:
    void report(Severity severity, const char* code, std::string message, const SourceLocation& where) {
        result_.diagnostics.push_back(Diagnostic{severity, code, std::move(message), where, {}});
    }
    std::vector<Element> include(const Element& inc, const Document& from, std::vector<fs::path>& chain);

    const SearchPath& searchPath_;
    const InlineOptions& options_;
    InlineResult& result_;
};

std::vector<Element> Inliner::include(const Element& inc, const Document& from, std::vector<fs::path>& chain) {
    std::string href(inc.attribute("href"));
    if (href.empty()) {
        report(Severity::Error, "xinclude/missing-href", "<" + inc.category + "> has no href attribute", inc.location);
        return {};
    }
    fs::path here = fs::path(from.path()).parent_path();
    std::optional<fs::path> found = searchPath_.find(href, &here);
    if (isCoreInclude(href, found, searchPath_)) {
        report(Severity::Note, "flatten/core-include",
               "the XInclude of core library file '" + href + "' is dropped: every MaterialX application loads it",
               inc.location);
        return {};
    }
    if (!found) {
        report(Severity::Error, "xinclude/unresolved",
               "cannot find included file '" + href + "' (looked beside '" + here.string() + "', then in the search path)",
               inc.location);
        return {};
    }
    fs::path canonical = canonicalPath(*found);
    for (const fs::path& step : chain)
        if (step == canonical) {
            report(Severity::Error, "xinclude/cycle", "include cycle: '" + href + "' includes itself, directly or not",
                   inc.location);
            return {};
        }
    if (seen.count(canonical)) return {};  // already inlined once; its elements are there
    if (chain.size() > options_.maxIncludeDepth) {
        report(Severity::Error, "xinclude/too-deep",
               "XIncludes nest deeper than " + std::to_string(options_.maxIncludeDepth) + " files (mxkit's limit)",
               inc.location);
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
    upgradeDocument(included);
    chain.push_back(canonical);
    expand(included.root, included, chain);
    chain.pop_back();
    std::vector<Element> children = std::move(included.root.children);
    for (const char* attr : kHierarchicalAttributes) {
        const Attribute* rootAttr = included.root.findAttribute(attr);
        if (!rootAttr) continue;
        for (Element& child : children)
            if (child.isElement() && !child.hasAttribute(attr)) child.attributes.push_back(*rootAttr);
    }
    return children;
}

void Inliner::expand(Element& container, const Document& doc, std::vector<fs::path>& chain) {
    for (std::size_t i = 0; i < container.children.size();) {
        Element& child = container.children[i];
        if (!isIncludeElement(child, doc.xincludePrefix)) {
            if (child.isElement()) expand(child, doc, chain);
            ++i;
            continue;
        }
        Element inc = std::move(child);
        std::vector<Element> replacement = include(inc, doc, chain);
        container.children.erase(container.children.begin() + static_cast<std::ptrdiff_t>(i));
        container.children.insert(container.children.begin() + static_cast<std::ptrdiff_t>(i),
                                  std::make_move_iterator(replacement.begin()), std::make_move_iterator(replacement.end()));
        i += replacement.size();  // their own includes were expanded with their own document's prefix
    }
}

}  // namespace

bool isCoreInclude(std::string_view href, const std::optional<fs::path>& resolved, const SearchPath& searchPath) {
    fs::path written{std::string(href)};
    if (written.is_relative() && isCoreLibraryFile(written)) return true;
    if (!resolved) return false;
    fs::path file = canonicalPath(*resolved);
    for (const SearchPathEntry& entry : searchPath.entries()) {
        if (entry.origin != "library") continue;
        fs::path root = canonicalPath(entry.directory);
        fs::path relative = file.lexically_relative(root);
        if (relative.empty() || *relative.begin() == "..") continue;
        if (isCoreLibraryFile(root.filename() / relative)) return true;
    }
    return false;
}

InlineResult inlineIncludes(const fs::path& file, const SearchPath& searchPath, const InlineOptions& options) {
    InlineResult result;
    result.files.push_back(file);
    ReadResult read = readDocumentFromFile(file, options.limits);
    result.diagnostics = std::move(read.diagnostics);
    if (!read.document) return result;
    result.document = std::move(read.document);
    upgradeDocument(*result.document);  // a flattened legacy document is written as 1.39
    Inliner inliner(searchPath, options, result);
    fs::path top = canonicalPath(file);
    inliner.seen.insert(top);
    std::vector<fs::path> chain{top};
    inliner.expand(result.document->root, *result.document, chain);
    // No include is left; the namespace declaration for them goes too.
    result.document->root.removeAttribute("xmlns:" + result.document->xincludePrefix);
    return result;
}

}  // namespace mxkit
