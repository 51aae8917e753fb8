#include "mxkit/resolve/filename.h"

#include "mxkit/archive/file_tree.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace mxkit {

namespace {

bool isRoot(const Element* e) { return e && e->is("materialx"); }

// Token values are plain attribute text whatever their declared type; surrounding whitespace is never part
// of an integer or a float, and for strings it is almost certainly a typing accident in a path.
std::string tokenText(std::string_view value) {
    std::size_t b = 0, e = value.size();
    while (b < e && std::isspace(static_cast<unsigned char>(value[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(value[e - 1]))) --e;
    return std::string(value.substr(b, e - b));
}

// One piece of a filename: literal text, or a token in one of the three bracket kinds.
struct Piece {
    char open = 0;          // '[', '<', '{', or 0 for text
    std::string_view raw;   // as written, brackets included
    std::string_view name;  // between the brackets
};

char closerOf(char open) { return open == '[' ? ']' : open == '<' ? '>' : '}'; }

// Splits a filename into text and tokens. An opening bracket becomes a token only when its closer follows
// before any other opening bracket of the same kind, and the name between is not empty; everything else is
// text, so a stray '[' or '<' (legal in a URI query or a file name) never breaks a value.
std::vector<Piece> scan(std::string_view s) {
    std::vector<Piece> pieces;
    std::size_t textStart = 0, i = 0;
    auto flushText = [&](std::size_t end) {
        if (end > textStart) pieces.push_back({0, s.substr(textStart, end - textStart), {}});
    };
    while (i < s.size()) {
        char c = s[i];
        if (c != '[' && c != '<' && c != '{') {
            ++i;
            continue;
        }
        char close = closerOf(c);
        std::size_t j = i + 1;
        while (j < s.size() && s[j] != close && s[j] != c) ++j;
        if (j < s.size() && s[j] == close && j > i + 1) {
            flushText(i);
            pieces.push_back({c, s.substr(i, j + 1 - i), s.substr(i + 1, j - i - 1)});
            i = j + 1;
            textStart = i;
        } else {
            // Not a token; a second opener found at j may start one, so resume there rather than past it.
            i = (j < s.size() && s[j] == c) ? j : i + 1;
        }
    }
    flushText(s.size());
    return pieces;
}

bool hasToken(std::string_view filename, char open) {
    for (const Piece& p : scan(filename))
        if (p.open == open) return true;
    return false;
}

std::string padded(int value, std::size_t digits) {
    std::string n = std::to_string(value < 0 ? -static_cast<long long>(value) : static_cast<long long>(value));
    if (n.size() < digits) n.insert(0, digits - n.size(), '0');
    return value < 0 ? "-" + n : n;
}

// {0Nframe}: N digits of padding. Up to three digits of N, so that a typo cannot ask for a huge string.
std::optional<std::size_t> framePadding(std::string_view name) {
    if (name.size() < 7 || name[0] != '0' || name.substr(name.size() - 5) != "frame") return std::nullopt;
    std::string_view digits = name.substr(1, name.size() - 6);
    if (digits.empty() || digits.size() > 3) return std::nullopt;
    std::size_t n = 0;
    for (char d : digits) {
        if (!std::isdigit(static_cast<unsigned char>(d))) return std::nullopt;
        n = n * 10 + static_cast<std::size_t>(d - '0');
    }
    return n;
}

std::optional<std::string> lookup(const std::map<std::string, std::string>& values, std::string_view name) {
    auto it = values.find(std::string(name));
    if (it == values.end()) return std::nullopt;
    return it->second;
}

std::optional<std::string> valueOf(const Piece& p, const SubstitutionContext& ctx) {
    switch (p.open) {
        case '[':
            return lookup(ctx.tokens, p.name);
        case '<':
            if (p.name == "UDIM") return ctx.udim ? std::optional<std::string>(padded(*ctx.udim, 4)) : std::nullopt;
            if (p.name == "UVTILE") {
                if (!ctx.uvTile) return std::nullopt;
                return "u" + std::to_string(ctx.uvTile->first) + "_v" + std::to_string(ctx.uvTile->second);
            }
            return lookup(ctx.geometry, p.name);
        case '{':
            if (p.name == "frame") return ctx.frame ? std::optional<std::string>(std::to_string(*ctx.frame)) : std::nullopt;
            if (std::optional<std::size_t> n = framePadding(p.name))
                return ctx.frame ? std::optional<std::string>(padded(*ctx.frame, *n)) : std::nullopt;
            return lookup(ctx.host, p.name);
        default:
            return std::string(p.raw);
    }
}

// RFC 3986: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ), then ':'. A one-letter scheme is a drive
// letter only on Windows; on POSIX "C:/x" is not a path this process could open anyway.
bool isUri(std::string_view s) {
    std::size_t colon = s.find(':');
    if (colon == std::string_view::npos || colon == 0) return false;
    if (!std::isalpha(static_cast<unsigned char>(s[0]))) return false;
    for (std::size_t i = 1; i < colon; ++i) {
        unsigned char c = static_cast<unsigned char>(s[i]);
        if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') return false;
    }
#ifdef _WIN32
    if (colon == 1) return false;
#endif
    return true;
}

}  // namespace

int udimOfTile(int u, int v) { return 1001 + u + 10 * v; }

std::map<std::string, std::string> visibleTokens(const ElementPath& path,
                                                 const std::map<std::string, std::string>& interfaceTokens) {
    std::map<std::string, std::string> tokens;
    // Nearest first, and emplace keeps the first value seen, so the nearest declaration wins.
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
        if (isRoot(*it)) continue;  // top-level tokens are not in any scope a filename input sees
        for (const Element* t : (*it)->childElements("token")) {
            const Attribute* value = t->findAttribute("value");
            if (!value || t->name().empty()) continue;  // a declaration without a value supplies nothing
            tokens.emplace(std::string(t->name()), tokenText(value->value));
        }
    }
    for (const auto& [name, value] : interfaceTokens) tokens.emplace(name, value);
    return tokens;
}

SubstitutionResult substituteFilename(std::string_view filename, const SubstitutionContext& context) {
    SubstitutionResult result;
    for (const Piece& p : scan(filename)) {
        if (std::optional<std::string> v = valueOf(p, context)) {
            result.text += *v;
            continue;
        }
        result.text += p.raw;
        std::string raw(p.raw);
        if (std::find(result.unresolved.begin(), result.unresolved.end(), raw) == result.unresolved.end())
            result.unresolved.push_back(std::move(raw));
    }
    return result;
}

bool hasGeometryToken(std::string_view filename) { return hasToken(filename, '<'); }
bool hasInterfaceToken(std::string_view filename) { return hasToken(filename, '['); }
bool hasHostToken(std::string_view filename) { return hasToken(filename, '{'); }

bool isUriReference(std::string_view filename) { return isUri(filename); }

bool isTilePattern(std::string_view filename) {
    return filename.find("<UDIM>") != std::string_view::npos || filename.find("<UVTILE>") != std::string_view::npos;
}

SubstitutionContext tileSubstitution(int udim) {
    int i = udim - kFirstUdim;
    SubstitutionContext tile;
    tile.udim = udim;
    tile.uvTile = std::make_pair(i % kUdimTilesPerSide + 1, i / kUdimTilesPerSide + 1);
    return tile;
}

std::optional<int> tileNamed(std::string_view pattern, std::string_view name) {
    if (!isTilePattern(pattern)) return std::nullopt;
    for (int udim = kFirstUdim; udim <= kLastUdim; ++udim)
        if (substituteFilename(pattern, tileSubstitution(udim)).text == name) return udim;
    return std::nullopt;
}

std::vector<FileTile> existingTiles(std::string_view pattern) {
    std::vector<FileTile> tiles;
    if (!isTilePattern(pattern)) return tiles;
    for (int udim = kFirstUdim; udim <= kLastUdim; ++udim) {
        SubstitutionContext tile = tileSubstitution(udim);
        std::filesystem::path file = substituteFilename(pattern, tile).text;
        std::error_code ec;
        if (std::filesystem::is_regular_file(file, ec) || isArchiveMemberFile(file)) tiles.push_back({*tile.udim, std::move(file)});
    }
    return tiles;
}

}  // namespace mxkit
