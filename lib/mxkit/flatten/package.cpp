#include "mxkit/flatten/package.h"

#include <map>
#include <regex>
#include <set>
#include <system_error>
#include <unistd.h>

#include "mxkit/flatten/filenames.h"
#include "mxkit/archive/sha256.h"
#include "mxkit/io/writer.h"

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
    std::vector<fs::path> files;
    std::string packageName;   // under textures/
    std::vector<std::string> targets;  // the name under textures/ of each of `files`
};

// The package name of each tile: the package pattern with each token replaced by the tile's own number.
std::vector<std::string> tileTargets(const std::string& sourcePattern, const std::string& packagePattern,
                                     const std::vector<fs::path>& tiles) {
    std::string re;
    for (std::size_t i = 0; i < sourcePattern.size(); ++i) {
        if (sourcePattern.compare(i, 6, "<UDIM>") == 0) { re += "([0-9]{4})"; i += 5; continue; }
        if (sourcePattern.compare(i, 8, "<UVTILE>") == 0) { re += "(u[0-9]+_v[0-9]+)"; i += 7; continue; }
        if (std::string_view("\\^$.|?*+()[]{}").find(sourcePattern[i]) != std::string_view::npos) re += '\\';
        re += sourcePattern[i];
    }
    std::regex pattern(re);
    std::vector<std::string> targets;
    for (const fs::path& tile : tiles) {
        std::smatch m;
        std::string name = tile.filename().string();
        std::regex_match(name, m, pattern);
        std::string target;
        std::size_t group = 1;
        for (std::size_t i = 0; i < packagePattern.size(); ++i) {
            std::size_t length = packagePattern.compare(i, 6, "<UDIM>") == 0 ? 6 : packagePattern.compare(i, 8, "<UVTILE>") == 0 ? 8 : 0;
            if (length && group < m.size()) {
                target += m[group++].str();
                i += length - 1;
            } else {
                target += packagePattern[i];
            }
        }
        targets.push_back(target);
    }
    return targets;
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
    std::error_code ec;
    fs::path dir = fs::absolute(dirGiven, ec).lexically_normal();
    if (!dir.has_filename()) dir = dir.parent_path();
    bool exists = fs::exists(fs::symlink_status(dir, ec));
    if (exists) {
        if (!fs::is_directory(fs::symlink_status(dir, ec))) {
            result.refused = true;
            result.diagnostics.push_back(error("package/not-a-folder", "'" + dir.string() + "' exists and is not a folder"));
            return result;
        }
        if (!fs::is_empty(dir, ec) && !options.force) {
            result.refused = true;
            result.diagnostics.push_back(error("package/not-empty",
                                               "'" + dir.string() + "' is not empty; give --force to replace it"));
            return result;
        }
    }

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

    // Names in the package: the safe base name; clashes (ignoring case, for case-insensitive receivers)
    // numbered in sorted order.
    std::set<std::string> taken;
    std::string documentName = safePackageName(input.filename().string());
    // A pattern takes the names of all its tiles, so that a tile never clashes with another file.
    for (auto& entry : references) {
        if (missing.count(entry.first)) continue;
        auto& r = entry.second;  // a plain reference, not a structured binding: lambdas capture it below
        std::string sourceName = r.source.filename().string();
        auto [stem, extension] = splitExtension(safePackageName(sourceName));
        auto targetsOf = [&](const std::string& candidate) {
            return isTilePattern(sourceName) ? tileTargets(sourceName, candidate, r.files) : std::vector<std::string>{candidate};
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
            const fs::path& file = r.files[i];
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

    // Into place: the old folder moves aside only now, and is removed once the new one stands.
    fs::path aside;
    if (exists) {
        aside = staging->parent_path() / (staging->filename().string() + ".old");
        fs::rename(dir, aside, ec);
        if (ec) return abandon(error("package/write", "cannot move '" + dir.string() + "' aside: " + ec.message()));
    }
    fs::rename(*staging, dir, ec);
    if (ec) {
        std::error_code ignored;
        if (exists) fs::rename(aside, dir, ignored);
        return abandon(error("package/write", "cannot rename the package into '" + dir.string() + "': " + ec.message()));
    }
    if (exists) fs::remove_all(aside, ec);
    result.ok = true;
    return result;
}

}  // namespace mxkit
