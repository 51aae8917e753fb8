#include "mxkit/lint/package.h"

#include <algorithm>
#include <memory>
#include <sstream>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "mxkit/io/reader.h"
#include "mxkit/semantics/file_reference.h"

namespace fs = std::filesystem;

namespace mxkit::lint {
namespace {

Diagnostic problem(SourceLocation where, std::string message) {
    Diagnostic d;
    d.code = "package/manifest";
    d.message = std::move(message);
    d.location = std::move(where);
    return d;
}

SourceLocation at(const std::shared_ptr<const std::string>& file, const LineTable& lines, std::size_t offset) {
    SourceLocation location;
    location.file = file;
    LineTable::Position p = lines.locate(offset);
    location.line = p.line;
    location.column = p.column;
    return location;
}

// Where the manifest writes `"key": <value>`: nlohmann::json keeps no positions, so the text is searched
// for the key followed by the value as JSON writes it. Nothing when the text spells it some other way.
std::optional<std::size_t> findKeyValue(const std::string& text, const std::string& key, const std::string& value) {
    std::string quotedKey = nlohmann::json(key).dump(), quotedValue = nlohmann::json(value).dump();
    for (std::size_t at = text.find(quotedKey); at != std::string::npos; at = text.find(quotedKey, at + 1)) {
        std::size_t i = at + quotedKey.size();
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        if (i >= text.size() || text[i] != ':') continue;
        ++i;
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        if (text.compare(i, quotedValue.size(), quotedValue) == 0) return at;
    }
    return std::nullopt;
}

bool isHex64(const std::string& s) {
    return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

// Every filename value (and implementation file=) of the document, as the semantic layer resolves it:
// fileprefix and tokens applied to filename values, file= taken as written.
void collectReferences(const Element& parent, ElementPath& path, const std::string& base,
                       std::vector<PackageReference>& out) {
    for (const Element& child : parent.children) {
        if (!child.isElement()) continue;
        path.push_back(&child);
        if (child.type() == "filename" && child.hasAttribute("value")) {
            SubstitutionResult resolved = resolveFilenameValue(path);
            if (!resolved.text.empty()) out.push_back({&child, "value", resolved.text, base});
        }
        if (child.is("implementation") && !child.attribute("file").empty()) {
            // Resolved against no search path: a package's references are taken relative to it alone.
            out.push_back({&child, "file", resolveImplementationFile(child, SearchPath{}).resolved, base});
        }
        collectReferences(child, path, base, out);
        path.pop_back();
    }
}

}  // namespace

bool isPackageFolder(const fs::path& folder) {
    std::error_code ec;
    return fs::is_directory(folder, ec) && fs::exists(folder / kManifestName, ec);
}

std::optional<fs::path> packageFolderOf(const fs::path& input) {
    std::error_code ec;
    if (isArchivePath(input) && fs::is_regular_file(input, ec)) return input;
    if (fs::is_directory(input, ec)) return isPackageFolder(input) ? std::optional<fs::path>(input) : std::nullopt;
    fs::path folder = input.parent_path();
    if (folder.empty()) folder = ".";
    if (input.filename() == kManifestName || isPackageFolder(folder)) return folder;
    return std::nullopt;
}

bool escapesPackage(const std::string& path, const std::string& base) {
    if (path.empty()) return false;
    if (path[0] == '/' || path[0] == '\\') return true;
    if (path.size() >= 2 && std::isalpha(static_cast<unsigned char>(path[0])) && path[1] == ':') return true;  // C:/x
    int depth = 0;
    std::string joined = base.empty() ? path : base + "/" + path;
    std::replace(joined.begin(), joined.end(), '\\', '/');
    std::stringstream parts(joined);
    std::string part;
    while (std::getline(parts, part, '/')) {
        if (part.empty() || part == ".") continue;
        if (part == "..") {
            if (--depth < 0) return true;
        } else {
            ++depth;
        }
    }
    return false;
}

std::string packagePath(const std::string& relative, const std::string& base) {
    std::string joined = base.empty() ? relative : base + "/" + relative;
    return fs::path(joined).lexically_normal().generic_string();
}

fs::path manifestFileOf(const fs::path& package) {
    std::error_code ec;
    if (isArchivePath(package) && fs::is_regular_file(package, ec)) return archiveMemberPath(package, kManifestName);
    return package / kManifestName;
}

PackageContext readPackage(const fs::path& folder) {
    PackageContext package;
    package.folder = folder;
    package.manifestFile = manifestFileOf(folder);
    auto file = std::make_shared<const std::string>(package.manifestFile.string());
    package.manifestLocation.file = file;
    package.tree = FileTree::open(folder, package.refused);
    if (!package.tree) return package;

    // The manifest and the documents are held to the reader's limit on a file, checked before reading.
    const std::uint64_t maxBytes = ReadLimits{}.maxFileBytes;
    std::string why;
    std::optional<std::string> manifestText = package.tree->read(kManifestName, &why, maxBytes);
    if (!manifestText) {
        package.manifestProblems.push_back(problem(package.manifestLocation, "manifest.json cannot be read: " + why));
        return package;
    }
    const std::string& text = *manifestText;
    LineTable lines(text);

    nlohmann::json json;
    try {
        json = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // e.byte is 1-based: the position of the character the parser stopped at.
        std::size_t offset = e.byte > 0 ? std::min<std::size_t>(e.byte - 1, text.size()) : 0;
        std::string message = e.what();
        if (std::size_t colon = message.find("syntax error"); colon != std::string::npos) message = message.substr(colon);
        package.manifestProblems.push_back(problem(at(file, lines, offset), "manifest.json is not valid JSON: " + message));
        return package;
    }
    SourceLocation start = at(file, lines, text.find_first_not_of(" \t\r\n") == std::string::npos ? 0 : text.find_first_not_of(" \t\r\n"));
    if (!json.is_object()) {
        package.manifestProblems.push_back(problem(start, "manifest.json is not a JSON object"));
        return package;
    }
    for (const auto& [key, value] : json.items())
        if (key != "document" && key != "files" && key != "library" && key != "tool")
            package.manifestProblems.push_back(problem(start, fmt::format("manifest.json has an unknown key '{}'", key)));

    // "library": a library package (mxflatten --package OUT LIBRARY_FOLDER).
    if (json.contains("library")) {
        const nlohmann::json& library = json["library"];
        package.isLibrary = true;
        if (!library.is_object() || !library.contains("name") || !library["name"].is_string() ||
            !library.contains("nodedefs") || !library["nodedefs"].is_array() || !library.contains("targets") ||
            !library["targets"].is_array())
            package.manifestProblems.push_back(
                problem(start, "manifest.json's \"library\" is not an object with \"name\", \"nodedefs\" and \"targets\""));
    }

    // "document"
    if (!json.contains("document")) {
        package.manifestProblems.push_back(problem(start, "manifest.json has no \"document\""));
    } else if (!json["document"].is_string() || json["document"].get<std::string>().empty()) {
        package.manifestProblems.push_back(problem(start, "manifest.json's \"document\" is not a file name"));
    } else {
        package.document = json["document"].get<std::string>();
        auto offset = findKeyValue(text, "document", package.document);
        package.documentLocation = offset ? at(file, lines, *offset) : start;
    }

    // "files"
    if (!json.contains("files")) {
        package.manifestProblems.push_back(problem(start, "manifest.json has no \"files\""));
    } else if (!json["files"].is_array()) {
        package.manifestProblems.push_back(problem(start, "manifest.json's \"files\" is not an array"));
    } else {
        package.filesRead = true;
        std::size_t index = 0;
        std::vector<std::string> seen;
        for (const nlohmann::json& item : json["files"]) {
            ++index;
            if (!item.is_object() || !item.contains("path") || !item["path"].is_string()) {
                package.manifestProblems.push_back(problem(start, fmt::format("manifest.json's files[{}] has no \"path\"", index - 1)));
                continue;
            }
            PackageEntry entry;
            entry.path = item["path"].get<std::string>();
            auto offset = findKeyValue(text, "path", entry.path);
            entry.location = offset ? at(file, lines, *offset) : start;
            if (item.contains("size") && item["size"].is_number_unsigned()) entry.size = item["size"].get<std::uint64_t>();
            else package.manifestProblems.push_back(problem(entry.location, fmt::format("'{}' has no \"size\" (a number of bytes)", entry.path)));
            if (item.contains("sha256") && item["sha256"].is_string() && isHex64(item["sha256"].get<std::string>()))
                entry.sha256 = item["sha256"].get<std::string>();
            else package.manifestProblems.push_back(problem(entry.location, fmt::format("'{}' has no \"sha256\" (64 lower-case hexadecimal digits)", entry.path)));
            if (!item.contains("source") || !item["source"].is_string())
                package.manifestProblems.push_back(problem(entry.location, fmt::format("'{}' has no \"source\"", entry.path)));
            for (const auto& [key, value] : item.items())
                if (key != "path" && key != "size" && key != "sha256" && key != "source")
                    package.manifestProblems.push_back(problem(entry.location, fmt::format("'{}' has an unknown key '{}'", entry.path, key)));
            std::string normal = packagePath(entry.path);
            if (std::find(seen.begin(), seen.end(), normal) != seen.end())
                package.manifestProblems.push_back(problem(entry.location, fmt::format("'{}' is listed twice", entry.path)));
            seen.push_back(normal);
            package.entries.push_back(std::move(entry));
        }
    }

    // The document: it must exist inside the package; it is read as written.
    auto readInside = [&](const std::string& name) -> std::optional<Document> {
        std::optional<std::string> bytes = package.tree->read(packagePath(name), nullptr, maxBytes);
        if (!bytes) return std::nullopt;
        ReadResult read = readDocumentFromString(*bytes, package.tree->displayPath(packagePath(name)).string());
        if (!read.document) return std::nullopt;
        return std::move(*read.document);
    };
    auto collect = [&](const Document& document, const std::string& name) {
        ElementPath path{&document.root};
        collectReferences(document.root, path, fs::path(packagePath(name)).parent_path().generic_string(), package.references);
    };
    if (!package.document.empty() && !escapesPackage(package.document)) {
        package.documentFile = package.tree->displayPath(packagePath(package.document));
        if (!package.tree->isFile(package.document)) {
            package.manifestProblems.push_back(problem(package.documentLocation,
                fmt::format("the document '{}' the manifest names is not in the package", package.document)));
        } else if ((package.raw = readInside(package.document))) {
            collect(*package.raw, package.document);
        }
    }
    // A library's other files: their implementations' sources and their textures are references too.
    if (package.isLibrary)
        for (const PackageEntry& entry : package.entries) {
            std::string name = packagePath(entry.path);
            if (escapesPackage(entry.path) || name == packagePath(package.document) || fs::path(name).extension() != ".mtlx")
                continue;
            if (std::optional<Document> document = readInside(name)) {
                package.libraryDocuments.push_back(std::move(*document));
                collect(package.libraryDocuments.back(), name);
            }
        }
    return package;
}

}  // namespace mxkit::lint
