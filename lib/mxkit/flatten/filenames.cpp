#include "mxkit/flatten/filenames.h"

#include <algorithm>
#include <regex>
#include <system_error>

namespace mxkit {

namespace fs = std::filesystem;

namespace {

fs::path absoluteNormal(const fs::path& p) {
    std::error_code ec;
    fs::path a = fs::absolute(p, ec);
    return (ec ? p : a).lexically_normal();
}

// A regular expression for the file names a pattern's tiles have.
std::regex tileRegex(const std::string& pattern) {
    std::string re;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern.compare(i, 6, "<UDIM>") == 0) {
            re += "[0-9]{4}";
            i += 5;
        } else if (pattern.compare(i, 8, "<UVTILE>") == 0) {
            re += "u[0-9]+_v[0-9]+";
            i += 7;
        } else {
            char c = pattern[i];
            if (std::string_view("\\^$.|?*+()[]{}").find(c) != std::string_view::npos) re += '\\';
            re += c;
        }
    }
    return std::regex(re);
}

bool isFilenameInput(const Element& e) {
    return e.isElement() && (e.is("input") || e.is("token")) && e.type() == "filename" &&
           e.hasAttribute("value");
}

}  // namespace

bool isTilePattern(std::string_view filename) {
    return filename.find("<UDIM>") != std::string_view::npos || filename.find("<UVTILE>") != std::string_view::npos;
}

bool isUriValue(std::string_view value) {
    std::size_t colon = value.find(':');
    if (colon == std::string_view::npos || colon < 2) return false;  // "C:" is a drive, not a scheme
    for (std::size_t i = 0; i < colon; ++i) {
        char c = value[i];
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.')) return false;
    }
    return true;
}

std::vector<fs::path> filesOfReference(const fs::path& reference) {
    std::vector<fs::path> files;
    std::error_code ec;
    std::string name = reference.filename().string();
    if (!isTilePattern(name)) {
        if (fs::is_regular_file(reference, ec)) files.push_back(reference);
        return files;
    }
    std::regex re = tileRegex(name);
    fs::path folder = reference.parent_path();
    for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
        std::string candidate = it->path().filename().string();
        if (std::regex_match(candidate, re) && fs::is_regular_file(it->path(), ec)) files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::optional<fs::path> locateReference(std::string_view filename, const std::string& documentFile,
                                        const SearchPath& searchPath, fs::path* expected) {
    fs::path reference{std::string(filename)};
    fs::path documentDirectory = fs::path(documentFile).parent_path();
    if (expected) *expected = absoluteNormal(reference.is_absolute() ? reference : documentDirectory / reference);
    if (filename.empty() || isUriValue(filename)) return std::nullopt;
    if (!isTilePattern(filename)) {
        if (auto found = locateFile(filename, documentFile, searchPath)) return absoluteNormal(*found);
        return std::nullopt;
    }
    // Tiles: the folder is searched for, as a file would be, and must hold one tile at least.
    std::vector<fs::path> candidates;
    if (reference.is_absolute()) candidates.push_back(reference);
    else {
        candidates.push_back(documentDirectory / reference);
        for (const SearchPathEntry& e : searchPath.entries()) candidates.push_back(e.directory / reference);
    }
    for (const fs::path& c : candidates)
        if (!filesOfReference(c).empty()) return absoluteNormal(c);
    return std::nullopt;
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
    std::vector<fs::path> candidates;
    if (folder.is_absolute()) candidates.push_back(folder);
    else {
        candidates.push_back(fs::path(documentFile).parent_path() / folder);
        for (const SearchPathEntry& e : searchPath.entries()) candidates.push_back(e.directory / folder);
    }
    std::error_code ec;
    for (const fs::path& c : candidates)
        if (fs::is_directory(c, ec)) return (absoluteNormal(c) / rest).generic_string();
    return text;
}

}  // namespace

std::string rebaseFilename(const ElementPath& path, const std::map<std::string, std::string>& interfaceTokens,
                           const std::string& documentFile, const SearchPath& searchPath, Diagnostics& diagnostics) {
    const Element& holder = *path.back();
    SubstitutionResult resolved = resolveFilenameValue(path, interfaceTokens);
    if (resolved.text.empty() || isUriValue(resolved.text)) return resolved.text;
    if (!resolved.unresolved.empty() || hasHostToken(resolved.text))
        return rebaseTokenised(resolved.text, documentFile, searchPath);
    fs::path expected;
    if (auto found = locateReference(resolved.text, documentFile, searchPath, &expected)) return found->generic_string();
    diagnostics.push_back(Diagnostic{Severity::Warning, "flatten/missing-file",
                                     "file '" + resolved.text + "' is not found (looked beside '" +
                                         fs::path(documentFile).parent_path().string() + "', then in the search path)",
                                     holder.location, {}});
    return expected.generic_string();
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
            if (Attribute* attr = child.findAttribute("file"); attr && !attr->value.empty() && !isUriValue(attr->value)) {
                fs::path expected;
                std::optional<fs::path> found = locateReference(attr->value, file, searchPath, &expected);
                if (!found)
                    diagnostics.push_back(Diagnostic{Severity::Warning, "flatten/missing-file",
                                                     "implementation source '" + attr->value + "' is not found",
                                                     attr->location, {}});
                attr->value = (found ? *found : expected).generic_string();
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
