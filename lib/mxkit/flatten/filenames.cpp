#include "mxkit/flatten/filenames.h"

#include <algorithm>
#include <system_error>

#include "mxkit/resolve/canonical_path.h"

namespace mxkit {

namespace fs = std::filesystem;

namespace {

bool isFilenameInput(const Element& e) {
    return e.isElement() && (e.is("input") || e.is("token")) && e.type() == "filename" &&
           e.hasAttribute("value");
}

}  // namespace

std::vector<FileTile> filesOfReference(const fs::path& reference) {
    if (isTilePattern(reference.string())) return existingTiles(reference.string());
    std::error_code ec;
    if (fs::is_regular_file(reference, ec)) return {FileTile{kFirstUdim, reference}};
    return {};
}

namespace {

// A value whose [interface] or {host} tokens have no value yet names no file, but the folder before its
// first token does: that folder is located as a file would be, and the rest is kept as written. When the
// folder is found nowhere, the value stays as it is, for the application to search.
std::string rebaseTokenised(const std::string& text, const std::string& documentFile, const SearchPath& searchPath) {
    fs::path value{text};
    fs::path folder, rest;
    bool inRest = false;
    for (const fs::path& part : value) {
        std::string s = part.string();
        inRest = inRest || s.find_first_of("[{") != std::string::npos;
        (inRest ? rest : folder) /= part;
    }
    if (folder.empty() || rest.empty()) return text;
    fs::path directory = fs::path(documentFile).parent_path();
    std::error_code ec;
    for (const fs::path& c : searchPath.candidates(folder, documentFile.empty() ? nullptr : &directory))
        if (fs::is_directory(c, ec)) return (absoluteNormal(c) / rest).generic_string();
    return text;
}

}  // namespace

std::string rebaseFilename(const ElementPath& path, const std::map<std::string, std::string>& interfaceTokens,
                           const std::string& documentFile, const SearchPath& searchPath, Diagnostics& diagnostics) {
    const Element& holder = *path.back();
    FileReference ref = resolveFileReference(path, searchPath, interfaceTokens, documentFile);
    switch (ref.kind) {
        case FileReference::Kind::Empty:
        case FileReference::Kind::Uri: return ref.resolved;
        case FileReference::Kind::Open: return rebaseTokenised(ref.resolved, ref.documentFile, searchPath);
        case FileReference::Kind::File:
        case FileReference::Kind::Tiles: break;
    }
    if (ref.found()) return ref.located.generic_string();
    diagnostics.push_back(Diagnostic{Severity::Warning, "flatten/missing-file",
                                     "file '" + ref.resolved + "' is not found (looked beside '" +
                                         fs::path(ref.documentFile).parent_path().string() + "', then in the search path)",
                                     holder.location, {}});
    return ref.expected.generic_string();
}

void forEachFilenameAttribute(Element& root, const std::function<void(Element& owner, Attribute& value)>& visit) {
    for (Element& child : root.children) {
        if (!child.isElement()) continue;
        if (isFilenameInput(child)) visit(child, *child.findAttribute("value"));
        if (child.is("implementation"))
            if (Attribute* file = child.findAttribute("file"); file && !file->value.empty()) visit(child, *file);
        forEachFilenameAttribute(child, visit);
    }
}

namespace {

void rebaseBelow(Element& element, ElementPath& path, const std::string& topFile, const SearchPath& searchPath,
                 Diagnostics& diagnostics) {
    for (Element& child : element.children) {
        if (!child.isElement()) continue;
        path.push_back(&child);
        const std::string& file = child.location.path().empty() ? topFile : child.location.path();
        if (isFilenameInput(child)) {
            std::string value = rebaseFilename(path, {}, file, searchPath, diagnostics);
            child.setAttribute("value", value);
        } else if (child.is("implementation")) {
            if (Attribute* attr = child.findAttribute("file"); attr && !attr->value.empty() && !isUriReference(attr->value)) {
                FileReference ref = resolveImplementationFile(child, searchPath, file);
                if (!ref.found())
                    diagnostics.push_back(Diagnostic{Severity::Warning, "flatten/missing-file",
                                                     "implementation source '" + attr->value + "' is not found",
                                                     attr->location, {}});
                if (ref.local()) attr->value = (ref.found() ? ref.located : ref.expected).generic_string();
            }
        }
        rebaseBelow(child, path, topFile, searchPath, diagnostics);
        path.pop_back();
    }
}

void removeFilePrefixes(Element& element) {
    element.removeAttribute("fileprefix");
    for (Element& child : element.children)
        if (child.isElement()) removeFilePrefixes(child);
}

}  // namespace

void rebaseFilenames(Document& document, const SearchPath& searchPath, Diagnostics& diagnostics) {
    ElementPath path{&document.root};
    rebaseBelow(document.root, path, document.path(), searchPath, diagnostics);
    removeFilePrefixes(document.root);
}

void writeFilenames(Document& document, PathStyle style, const fs::path& documentDirectory) {
    fs::path base = absoluteNormal(documentDirectory);
    forEachFilenameAttribute(document.root, [&](Element&, Attribute& value) {
        fs::path p{value.value};
        if (!p.is_absolute()) return;
        if (style == PathStyle::Absolute) value.value = p.lexically_normal().generic_string();
        else value.value = p.lexically_normal().lexically_relative(base).generic_string();
    });
}

}  // namespace mxkit
