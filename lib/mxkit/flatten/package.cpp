#include "mxkit/flatten/package.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <set>
#include <system_error>
#include <unistd.h>

#include "mxkit/archive/archive.h"
#include "mxkit/archive/file_tree.h"
#include "mxkit/flatten/filenames.h"
#include "mxkit/archive/sha256.h"
#include "mxkit/io/writer.h"
#include "mxkit/resolve/canonical_path.h"
#include "mxkit/semantics/file_reference.h"
#include "mxkit/version.h"

namespace mxkit {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFolder = "textures";

Diagnostic error(std::string code, std::string message, SourceLocation where = {}) {
    return Diagnostic{Severity::Error, std::move(code), std::move(message), std::move(where), {}};
}

// Splits "grid.<UDIM>.png" into stem "grid.<UDIM>" and extension ".png"; a name with no extension has none.
std::pair<std::string, std::string> splitExtension(const std::string& name) {
    std::size_t dot = name.rfind('.');
    if (dot == std::string::npos || dot == 0 || name.find('>', dot) != std::string::npos) return {name, ""};
    return {name.substr(0, dot), name.substr(dot)};
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// A fresh folder beside `dir`, named after it.
std::optional<fs::path> makeStagingFolder(const fs::path& dir, std::error_code& ec) {
    fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    for (int attempt = 0; attempt < 1000; ++attempt) {
        fs::path candidate = parent / ("." + dir.filename().string() + ".mxflatten-" + std::to_string(::getpid()) + "-" +
                                       std::to_string(attempt));
        if (fs::create_directory(candidate, ec)) return candidate;
        if (ec) return std::nullopt;
    }
    return std::nullopt;
}

struct Reference {
    fs::path source;           // absolute, as the document names it (a tile pattern stays a pattern)
    std::vector<FileTile> files;
    std::string packageName;   // under textures/
    std::vector<std::string> targets;  // the name under textures/ of each of `files`
};

// The package name of each tile: the package pattern with its tokens naming the tile.
std::vector<std::string> tileTargets(const std::string& packagePattern, const std::vector<FileTile>& tiles) {
    std::vector<std::string> targets;
    for (const FileTile& tile : tiles) targets.push_back(substituteFilename(packagePattern, tileSubstitution(tile.udim)).text);
    return targets;
}

// Names in the package for `references` (all but `skip`), each under one folder: the safe base name;
// clashes with `taken` and with one another (ignoring case, for case-insensitive receivers) numbered
// _2, _3 ... in sorted order of the sources. A pattern takes the names of all its tiles, so that a tile
// never clashes with another file. The names given are added to `taken`.
void nameReferences(std::map<std::string, Reference>& references, const std::set<std::string>& skip, std::set<std::string>& taken) {
    for (auto& entry : references) {
        if (skip.count(entry.first)) continue;
        auto& r = entry.second;  // a plain reference, not a structured binding: lambdas capture it below
        std::string sourceName = r.source.filename().string();
        auto [stem, extension] = splitExtension(safePackageName(sourceName));
        auto targetsOf = [&](const std::string& candidate) {
            return isTilePattern(sourceName) ? tileTargets(candidate, r.files) : std::vector<std::string>{candidate};
        };
        auto free = [&](const std::vector<std::string>& targets) {
            for (const std::string& t : targets)
                if (taken.count(lower(t))) return false;
            return true;
        };
        std::string candidate = stem + extension;
        for (int n = 2; !free(targetsOf(candidate)); ++n) candidate = stem + "_" + std::to_string(n) + extension;
        r.packageName = candidate;
        r.targets = targetsOf(candidate);
        for (const std::string& t : r.targets) taken.insert(lower(t));
    }
}

// Where a package goes: a folder, or an archive (.zip/.mtlz) when the name says so.
struct Destination {
    fs::path path;  // absolute, lexically normal
    bool archive = false;
    bool exists = false;
};

// Refuses a destination that is not a folder (or not a file, for an archive) or is taken without --force.
std::optional<Destination> checkDestination(const fs::path& given, const PackageOptions& options, PackageResult& result) {
    std::error_code ec;
    Destination d;
    d.path = fs::absolute(given, ec).lexically_normal();
    if (!d.path.has_filename()) d.path = d.path.parent_path();
    d.archive = isArchivePath(d.path);
    fs::file_status status = fs::symlink_status(d.path, ec);
    d.exists = fs::exists(status);
    auto refuse = [&](const char* code, std::string message) -> std::optional<Destination> {
        result.refused = true;
        result.diagnostics.push_back(error(code, std::move(message)));
        return std::nullopt;
    };
    if (!d.exists) return d;
    if (d.archive) {
        if (!fs::is_regular_file(status)) return refuse("package/not-a-file", "'" + d.path.string() + "' exists and is not a file");
        if (!options.force) return refuse("package/exists", "'" + d.path.string() + "' exists; give --force to replace it");
        return d;
    }
    if (!fs::is_directory(status)) return refuse("package/not-a-folder", "'" + d.path.string() + "' exists and is not a folder");
    if (!fs::is_empty(d.path, ec) && !options.force)
        return refuse("package/not-empty", "'" + d.path.string() + "' is not empty; give --force to replace it");
    return d;
}

// A complete package, assembled in `staging`, into its place: the folder renamed (an old one moved aside
// only now, removed once the new one stands), or the archive written, `first` as its first entry and
// every other file after it in sorted order. The staging folder is gone afterwards either way.
std::optional<Diagnostic> putInPlace(const fs::path& staging, const Destination& destination, const std::string& first) {
    std::error_code ec;
    if (destination.archive) {
        std::vector<ArchiveMember> members{{first, staging / first}};
        std::vector<std::string> rest;
        for (auto it = fs::recursive_directory_iterator(staging, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
            if (std::error_code entryError; !it->is_directory(entryError)) rest.push_back(it->path().lexically_relative(staging).generic_string());
        std::sort(rest.begin(), rest.end());
        for (const std::string& name : rest)
            if (name != first) members.push_back({name, staging / name});
        std::optional<Diagnostic> failed = writeArchive(destination.path, members);
        fs::remove_all(staging, ec);
        return failed;
    }
    fs::path aside;
    if (destination.exists) {
        aside = staging.parent_path() / (staging.filename().string() + ".old");
        fs::rename(destination.path, aside, ec);
        if (ec) return error("package/write", "cannot move '" + destination.path.string() + "' aside: " + ec.message());
    }
    fs::rename(staging, destination.path, ec);
    if (ec) {
        std::error_code ignored;
        if (destination.exists) fs::rename(aside, destination.path, ignored);
        return error("package/write", "cannot rename the package into '" + destination.path.string() + "': " + ec.message());
    }
    if (destination.exists) fs::remove_all(aside, ec);
    return std::nullopt;
}

}  // namespace

std::string safePackageName(const std::string& baseName) {
    std::string out;
    for (std::size_t i = 0; i < baseName.size(); ++i) {
        char c = baseName[i];
        if (baseName.compare(i, 6, "<UDIM>") == 0) { out += "<UDIM>"; i += 5; continue; }
        if (baseName.compare(i, 8, "<UVTILE>") == 0) { out += "<UVTILE>"; i += 7; continue; }
        bool safe = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
        out += safe ? c : '_';
    }
    if (out.empty()) out = "file";
    if (out[0] == '.') out[0] = '_';  // no hidden files, no "." or ".."
    return out;
}

PackageResult writePackage(Document document, const fs::path& input, const fs::path& dirGiven, const PackageOptions& options) {
    PackageResult result;
    std::optional<Destination> destination = checkDestination(dirGiven, options, result);
    if (!destination) return result;
    const fs::path& dir = destination->path;
    std::error_code ec;

    // Every referenced file, by its absolute name; a sorted map makes the naming deterministic.
    std::map<std::string, Reference> references;
    std::map<std::string, SourceLocation> firstUse;
    forEachFilenameAttribute(document.root, [&](Element& owner, Attribute& value) {
        fs::path p{value.value};
        if (!p.is_absolute()) return;
        if (hasInterfaceToken(value.value) || hasHostToken(value.value)) {
            result.diagnostics.push_back(Diagnostic{Severity::Warning, "package/token",
                                                    "'" + value.value + "' still holds a token; it is not packaged",
                                                    owner.location, {}});
            return;
        }
        Reference& r = references[value.value];
        r.source = p;
        firstUse.emplace(value.value, owner.location);
    });
    std::set<std::string> missing;
    for (auto& [name, r] : references) {
        r.files = filesOfReference(r.source);
        if (!r.files.empty()) continue;
        missing.insert(name);
        result.diagnostics.push_back(Diagnostic{options.allowMissing ? Severity::Warning : Severity::Error, "package/missing",
                                                "referenced file '" + name + "' does not exist" +
                                                    (options.allowMissing ? "; the reference is kept" : ""),
                                                firstUse[name], {}});
    }
    if (hasErrors(result.diagnostics)) return result;

    std::set<std::string> taken;
    std::string documentName = safePackageName(input.filename().string());
    nameReferences(references, missing, taken);

    std::optional<fs::path> staging = makeStagingFolder(dir, ec);
    if (!staging) {
        result.diagnostics.push_back(error("package/write", "cannot create a folder beside '" + dir.string() + "': " + ec.message()));
        return result;
    }
    auto abandon = [&](Diagnostic d) {
        result.diagnostics.push_back(std::move(d));
        std::error_code ignored;
        fs::remove_all(*staging, ignored);
        return result;
    };
    // Sources are recorded relative to the input document's folder: the manifest then says where each file
    // came from without the packaging machine's layout, and the same sources give the same package anywhere.
    std::error_code inputError;
    const fs::path inputFolder = fs::absolute(input, inputError).lexically_normal().parent_path();
    auto addEntry = [&](const std::string& packagePath, const fs::path& written, const fs::path& source) -> bool {
        std::optional<std::string> digest = sha256HexOfFile(written);
        std::error_code sizeError;
        std::uintmax_t size = fs::file_size(written, sizeError);
        if (!digest || sizeError) return false;
        fs::path relative = source.lexically_normal().lexically_proximate(inputFolder);
        result.manifest.files.push_back(ManifestEntry{packagePath, size, *digest, relative.generic_string()});
        return true;
    };

    if (!references.empty() && !fs::create_directory(*staging / kFolder, ec))
        return abandon(error("package/write", "cannot create '" + (*staging / kFolder).string() + "': " + ec.message()));
    for (auto& [name, r] : references) {
        if (missing.count(name)) continue;
        for (std::size_t i = 0; i < r.files.size(); ++i) {
            const fs::path& file = r.files[i].file;
            const std::string& target = r.targets[i];
            fs::path written = *staging / kFolder / target;
            // copy_file follows a symlink: the package gets the file's contents, never a link.
            if (!fs::copy_file(file, written, fs::copy_options::none, ec))
                return abandon(error("package/write", "cannot copy '" + file.string() + "': " + ec.message()));
            if (!addEntry(std::string(kFolder) + "/" + target, written, file))
                return abandon(error("package/write", "cannot read back '" + written.string() + "'"));
        }
    }
    forEachFilenameAttribute(document.root, [&](Element&, Attribute& value) {
        auto it = references.find(value.value);
        if (it == references.end() || missing.count(value.value)) return;
        value.value = std::string(kFolder) + "/" + it->second.packageName;
    });

    // Any other absolute value (a missing file kept with --allow-missing) stays absolute: it names where the
    // file was expected, which no path inside the package would.
    writeFilenames(document, PathStyle::Absolute, dir);
    fs::path documentPath = *staging / documentName;
    if (std::optional<Diagnostic> failed = writeDocumentToFile(document, documentPath)) return abandon(*failed);
    std::error_code absError;
    if (!addEntry(documentName, documentPath, fs::absolute(input, absError).lexically_normal()))
        return abandon(error("package/write", "cannot read back '" + documentPath.string() + "'"));
    result.manifest.document = documentName;
    if (std::optional<Diagnostic> failed = writeFileAtomically(*staging / "manifest.json", manifestToJson(result.manifest)))
        return abandon(*failed);

    if (std::optional<Diagnostic> failed = putInPlace(*staging, *destination, documentName)) return abandon(*failed);
    result.ok = true;
    return result;
}

}  // namespace mxkit

namespace mxkit {

namespace {

bool definesSomething(const Document& document) {
    static const std::set<std::string, std::less<>> kDefinitions{"nodedef", "implementation", "typedef", "targetdef",
                                                                 "geompropdef", "unitdef", "unittypedef", "attributedef"};
    for (const Element& child : document.root.children) {
        if (!child.isElement()) continue;
        if (kDefinitions.count(child.category) || (child.is("nodegraph") && child.hasAttribute("nodedef"))) return true;
    }
    return false;
}

// The files a source file includes with `#include "name"` (GLSL, OSL), as written.
std::vector<std::string> includesOf(const std::string& text) {
    std::vector<std::string> names;
    std::size_t at = 0;
    while (at < text.size()) {
        std::size_t end = text.find('\n', at);
        std::string line = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
        at = end == std::string::npos ? text.size() : end + 1;
        std::size_t i = line.find_first_not_of(" \t");
        if (i == std::string::npos || line[i] != '#') continue;
        i = line.find_first_not_of(" \t", i + 1);
        if (i == std::string::npos || line.compare(i, 7, "include") != 0) continue;
        std::size_t open = line.find('"', i + 7), close = open == std::string::npos ? open : line.find('"', open + 1);
        if (close != std::string::npos) names.push_back(line.substr(open + 1, close - open - 1));
    }
    return names;
}

// A new value for the attribute whose name is at `at`.
struct ValueEdit {
    SourceLocation at;
    std::string attribute, value;
};

// Replaces, in a document's text, the values of the attributes named at the edits' locations, leaving every
// other byte as it is. An edit whose location does not hold its attribute is an error (nothing is changed).
std::optional<Diagnostic> editValues(std::string& text, std::vector<ValueEdit> edits) {
    std::vector<std::size_t> lineStarts{0};
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') lineStarts.push_back(i + 1);
    struct Span {
        std::size_t from, to;
        std::string value;
    };
    std::vector<Span> spans;
    for (const ValueEdit& e : edits) {
        auto fail = [&] { return error("package/write", "cannot rewrite the " + e.attribute + " attribute at " + e.at.str(), e.at); };
        if (!e.at.known() || e.at.line > lineStarts.size()) return fail();
        std::size_t at = lineStarts[e.at.line - 1];
        // Columns count code points: UTF-8 continuation bytes are not columns.
        for (std::uint32_t column = 1; column < e.at.column && at < text.size(); ++column)
            do ++at; while (at < text.size() && (static_cast<unsigned char>(text[at]) & 0xC0) == 0x80);
        if (text.compare(at, e.attribute.size(), e.attribute) != 0) return fail();
        std::size_t i = text.find_first_not_of(" \t\r\n", at + e.attribute.size());
        if (i == std::string::npos || text[i] != '=') return fail();
        i = text.find_first_not_of(" \t\r\n", i + 1);
        if (i == std::string::npos || (text[i] != '"' && text[i] != '\'')) return fail();
        std::size_t close = text.find(text[i], i + 1);
        if (close == std::string::npos) return fail();
        std::string escaped;
        for (char c : e.value) escaped += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
        spans.push_back({i + 1, close, escaped});
    }
    std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.from > b.from; });
    for (const Span& span : spans) text.replace(span.from, span.to - span.from, span.value);
    return std::nullopt;
}

bool followsIncludes(const fs::path& source) {
    std::string extension = lower(source.extension().string());
    return extension == ".glsl" || extension == ".osl" || extension == ".h" || extension == ".inline";
}

}  // namespace

PackageResult writeLibraryPackage(const LibrarySet& libraries, const fs::path& folderGiven, const fs::path& out,
                                  const LibraryPackageOptions& options) {
    PackageResult result;
    PackageOptions placeOptions;
    placeOptions.force = options.force;
    std::optional<Destination> destination = checkDestination(out, placeOptions, result);
    if (!destination) return result;
    std::error_code ec;
    const fs::path folder = fs::absolute(folderGiven, ec).lexically_normal();
    const fs::path root = folder.has_filename() ? folder : folder.parent_path();
    const std::string name = root.filename().string();
    auto inLibrary = [&](const fs::path& file) -> std::optional<std::string> {
        fs::path relative = absoluteNormal(file).lexically_relative(root);
        std::string text = relative.generic_string();
        if (relative.empty() || text == ".." || text.rfind("../", 0) == 0) return std::nullopt;
        return text;
    };

    // Targets an implementation may have to be packaged: the chosen ones and those they inherit from.
    std::set<std::string> wanted;
    for (const std::string& target : options.targets)
        for (const std::string& t : libraries.matchingTargets(target)) wanted.insert(t);
    auto chosen = [&](std::string_view targets) {
        if (options.targets.empty() || targets.empty()) return true;
        std::string list(targets);
        std::size_t start = 0;
        while (start <= list.size()) {
            std::size_t comma = list.find(',', start);
            std::string one = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            one.erase(0, one.find_first_not_of(' '));
            one.erase(one.find_last_not_of(' ') + 1);
            if (wanted.count(one)) return true;
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
        return false;
    };

    // The library's files: what it defines, implementation files only for a chosen target, and whatever a
    // kept file XIncludes.
    std::map<std::string, fs::path> files;  // package path below <name>/ -> source
    std::set<std::string> implementedTargets;
    std::vector<const LibraryFile*> kept;
    SearchPath searchPath;
    for (const fs::path& r : libraries.roots()) searchPath.addLibraryRoot(r);
    for (const LibraryFile* file : libraries.files()) {
        if (!file->document || absoluteNormal(file->root) != absoluteNormal(root)) continue;
        std::optional<std::string> relative = inLibrary(file->path);
        if (!relative) continue;
        const Document& document = *file->document;
        bool included = file->includedAt.known(), implementations = false, anyChosen = false;
        for (const Element& child : document.root.children)
            if (child.is("implementation")) {
                implementations = true;
                if (chosen(child.attribute("target"))) anyChosen = true;
            }
        if (!included && !definesSomething(document)) continue;
        if (!included && implementations && !anyChosen) continue;
        files[*relative] = file->path;
        kept.push_back(file);
    }
    std::string definitions = name + "_defs.mtlx";
    if (!files.count(definitions)) {
        result.diagnostics.push_back(error("package/no-definitions", "'" + (root / definitions).string() +
                                                                         "' does not exist: a library folder holds <libname>_defs.mtlx"));
        return result;
    }

    // Sources and textures, located as every tool locates them. One outside the library folder is copied
    // to <libname>/resources/ and the value naming it rewritten to that copy, relative to its document;
    // one whose value cannot be rewritten to mean the copy is refused.
    auto addFound = [&](const fs::path& file) { files.emplace(*inLibrary(file), file); };
    std::map<std::string, Reference> outside;  // by the file or tile pattern located
    struct Rewrite {
        std::string document;  // below <libname>/
        SourceLocation at;     // the attribute's name
        std::string attribute, key;
    };
    std::vector<Rewrite> rewrites;
    auto refuseOutside = [&](const fs::path& file, const SourceLocation& where, const std::string& what, const std::string& why) {
        result.diagnostics.push_back(error("package/outside-library",
                                           what + " '" + file.string() + "' is outside the library folder '" + root.string() +
                                               "' and cannot be copied into the package: " + why,
                                           where));
    };
    auto copyOutside = [&](const LibraryFile* document, const fs::path& located, std::vector<FileTile> tiles, const Attribute& attribute) {
        Reference& r = outside[located.string()];
        r.source = located;
        r.files = std::move(tiles);
        rewrites.push_back({*inLibrary(document->path), attribute.location, attribute.name, located.string()});
    };
    for (const LibraryFile* file : kept) {
        ElementPath path;
        std::function<void(const Element&)> walk = [&](const Element& element) {
            path.push_back(&element);
            if (element.is("implementation") && !element.attribute("file").empty() && chosen(element.attribute("target"))) {
                if (!element.attribute("target").empty()) implementedTargets.insert(std::string(element.attribute("target")));
                FileReference source = resolveImplementationFile(element, searchPath, file->path.string());
                const Attribute* attribute = element.findAttribute("file");
                if (source.kind == FileReference::Kind::File && !source.found()) {
                    result.diagnostics.push_back(error("package/missing", "implementation source '" + source.value + "' does not exist",
                                                       attribute ? attribute->location : element.location));
                } else if (source.found() && !inLibrary(source.located)) {
                    // A copy under resources/ has none of the files the source includes beside it.
                    std::vector<std::string> besides;
                    if (followsIncludes(source.located))
                        if (std::optional<std::string> text = readFileBytes(source.located))
                            for (const std::string& include : includesOf(*text))
                                if (fs::is_regular_file(source.located.parent_path() / include, ec)) besides.push_back(include);
                    if (!besides.empty())
                        refuseOutside(source.located, attribute->location, "implementation source",
                                      "it includes '" + besides.front() + "' beside it, which a copy would not find");
                    else
                        copyOutside(file, source.located, {FileTile{kFirstUdim, source.located}}, *attribute);
                } else if (source.found() && files.emplace(*inLibrary(source.located), source.located).second) {
                    // The sources a source includes, beside it, when they belong to the library.
                    std::vector<fs::path> pending{source.located};
                    while (!pending.empty()) {
                        fs::path current = pending.back();
                        pending.pop_back();
                        if (!followsIncludes(current)) continue;
                        std::ifstream in(current, std::ios::binary);
                        std::stringstream text;
                        text << in.rdbuf();
                        for (const std::string& include : includesOf(text.str())) {
                            fs::path candidate = absoluteNormal(current.parent_path() / include);
                            if (!fs::is_regular_file(candidate, ec) || !inLibrary(candidate)) continue;
                            if (files.emplace(*inLibrary(candidate), candidate).second) pending.push_back(candidate);
                        }
                    }
                }
            } else if ((element.is("input") || element.is("token")) && element.type() == "filename" &&
                       !element.attribute("value").empty()) {
                FileReference texture = resolveFileReference(path, searchPath, {}, file->path.string());
                bool tiles = texture.kind == FileReference::Kind::Tiles;
                const Attribute* value = element.findAttribute("value");
                if (texture.found() && inLibrary(texture.located)) {
                    if (tiles) {
                        for (const FileTile& tile : texture.tiles) addFound(tile.file);
                    } else {
                        addFound(texture.located);
                    }
                } else if (texture.found() && element.is("token")) {
                    refuseOutside(texture.located, element.location, "texture",
                                  "a <token>'s value is substituted into other values, which a rewritten one would not keep");
                } else if (texture.found() && texture.resolved != texture.value) {
                    refuseOutside(texture.located, element.location, "texture",
                                  "its value '" + texture.value + "' takes a fileprefix or [token]s, which a rewritten one would not keep");
                } else if (texture.found()) {
                    copyOutside(file, texture.located, tiles ? texture.tiles : std::vector<FileTile>{{kFirstUdim, texture.located}}, *value);
                } else if (texture.local()) {
                    result.diagnostics.push_back(Diagnostic{Severity::Warning, "package/missing",
                                                            "texture '" + texture.resolved + "' does not exist; it is not packaged",
                                                            element.location, {}});
                }
            }
            for (const Element& child : element.children)
                if (child.isElement()) walk(child);
            path.pop_back();
        };
        walk(file->document->root);
    }
    if (hasErrors(result.diagnostics)) return result;

    // The copies' names: clear of the library's own resources/ files and of one another.
    std::set<std::string> taken;
    const std::string kResources = "resources/";
    for (const auto& entry : files)
        if (entry.first.rfind(kResources, 0) == 0) taken.insert(lower(entry.first.substr(kResources.size())));
    nameReferences(outside, {}, taken);
    std::map<std::string, std::string> sourceOf;  // package path below <libname>/ -> where it came from
    for (const auto& [key, r] : outside)
        for (std::size_t i = 0; i < r.files.size(); ++i) {
            files.emplace(kResources + r.targets[i], r.files[i].file);
            sourceOf[kResources + r.targets[i]] = absoluteNormal(r.files[i].file).lexically_proximate(root).generic_string();
        }
    // The new values, by document: the copy relative to the document's folder inside the package.
    std::map<std::string, std::vector<ValueEdit>> edits;
    for (const Rewrite& w : rewrites) {
        fs::path folder = fs::path(w.document).parent_path();
        fs::path copy = kResources + outside[w.key].packageName;
        std::string value = folder.empty() ? copy.generic_string() : copy.lexically_relative(folder).generic_string();
        edits[w.document].push_back({w.at, w.attribute, value});
    }

    Manifest& manifest = result.manifest;
    manifest.document = name + "/" + definitions;
    manifest.tool = std::string("mxflatten ") + MXKIT_VERSION;
    ManifestLibrary library;
    library.name = name;
    for (const NodeDef* nd : libraries.nodeDefs()) {
        const LibraryFile* file = libraries.fileOf(nd->element);
        if (file && std::find(kept.begin(), kept.end(), file) != kept.end()) library.nodedefs.push_back({nd->name, nd->node, nd->version});
    }
    library.targets = options.targets.empty() ? std::vector<std::string>(implementedTargets.begin(), implementedTargets.end())
                                              : options.targets;
    manifest.library = std::move(library);

    std::optional<fs::path> staging = makeStagingFolder(destination->path, ec);
    if (!staging) {
        result.diagnostics.push_back(error("package/write", "cannot create a folder beside '" + destination->path.string() + "': " + ec.message()));
        return result;
    }
    auto abandon = [&](Diagnostic d) {
        result.diagnostics.push_back(std::move(d));
        std::error_code ignored;
        fs::remove_all(*staging, ignored);
        return result;
    };
    for (const auto& [relative, source] : files) {
        fs::path written = *staging / name / relative;
        fs::create_directories(written.parent_path(), ec);
        if (auto edit = edits.find(relative); !ec && edit != edits.end()) {
            // A document naming copies: its bytes but for the values rewritten.
            std::optional<std::string> text = readFileBytes(source);
            if (!text) return abandon(error("package/write", "cannot read '" + source.string() + "'"));
            if (std::optional<Diagnostic> failed = editValues(*text, edit->second)) return abandon(*failed);
            if (std::optional<Diagnostic> failed = writeFileAtomically(written, *text)) return abandon(*failed);
        } else if (ec || !fs::copy_file(source, written, fs::copy_options::none, ec)) {
            return abandon(error("package/write", "cannot copy '" + source.string() + "': " + ec.message()));
        }
        std::optional<std::string> digest = sha256HexOfFile(written);
        std::error_code sizeError;
        std::uintmax_t size = fs::file_size(written, sizeError);
        if (!digest || sizeError) return abandon(error("package/write", "cannot read back '" + written.string() + "'"));
        auto from = sourceOf.find(relative);
        manifest.files.push_back(ManifestEntry{name + "/" + relative, size, *digest, from == sourceOf.end() ? relative : from->second});
    }
    if (std::optional<Diagnostic> failed = writeFileAtomically(*staging / "manifest.json", manifestToJson(manifest)))
        return abandon(*failed);
    if (std::optional<Diagnostic> failed = putInPlace(*staging, *destination, manifest.document)) return abandon(*failed);
    result.ok = true;
    return result;
}

}  // namespace mxkit
