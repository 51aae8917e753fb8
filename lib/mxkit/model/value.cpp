#include "mxkit/model/value.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>
#include <utility>

namespace mxkit {

namespace {

// Struct values may nest struct values; a hostile document could nest them without end, so the recursion
// that follows the braces stops here with an error instead of exhausting the stack.
constexpr int kMaxStructDepth = 32;
// Messages quote the offending text; a multi-megabyte component would make them unreadable.
constexpr std::size_t kMaxQuoted = 40;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// A piece of the value string together with where it starts, so every error can point into the original.
struct Span {
    std::string_view text;
    std::size_t offset = 0;

    Span sub(std::size_t pos, std::size_t count = std::string_view::npos) const {
        return {text.substr(pos, count), offset + pos};
    }
    std::size_t end() const { return offset + text.size(); }
};

Span trim(Span s) {
    std::size_t b = 0;
    std::size_t e = s.text.size();
    while (b < e && isSpace(s.text[b])) ++b;
    while (e > b && isSpace(s.text[e - 1])) --e;
    return s.sub(b, e - b);
}

std::string quote(std::string_view text) {
    if (text.size() <= kMaxQuoted) return "'" + std::string(text) + "'";
    std::size_t cut = kMaxQuoted - 3;
    // Never cut a UTF-8 sequence in half: back up to the start of the code point.
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    return "'" + std::string(text.substr(0, cut)) + "...'";
}

// Comma-separated components, each trimmed; an empty (or blank) text has none, which is how arrays are empty.
// Scalars and the comma form of struct values split this way.
std::vector<Span> splitComponents(Span text) {
    std::vector<Span> parts;
    if (trim(text).text.empty()) return parts;
    parts.reserve(static_cast<std::size_t>(std::count(text.text.begin(), text.text.end(), ',')) + 1);
    std::size_t start = 0;
    for (std::size_t i = 0; i <= text.text.size(); ++i) {
        if (i == text.text.size() || text.text[i] == ',') {
            parts.push_back(trim(text.sub(start, i - start)));
            start = i + 1;
        }
    }
    return parts;
}

// The components of a vector, colour, matrix or numeric array, split as MaterialX's reader splits them: any
// run of commas and spaces separates, so "0.5 0.25", "0.5, 0.25" and "0.5,,0.25" are the same two numbers,
// and separators at either end are dropped. Other whitespace (a tab, a newline written as a character
// reference) does not separate; around a component it is trimmed, as a C++ stream skips it.
std::vector<Span> splitAtSeparators(Span text) {
    std::vector<Span> parts;
    auto separates = [](char c) { return c == ',' || c == ' '; };
    std::size_t i = 0;
    const std::size_t n = text.text.size();
    while (i < n) {
        while (i < n && separates(text.text[i])) ++i;
        std::size_t start = i;
        while (i < n && !separates(text.text[i])) ++i;
        if (i > start) parts.push_back(trim(text.sub(start, i - start)));
    }
    // A text of other whitespace alone has no component either, as an empty one has.
    if (parts.size() == 1 && parts.front().text.empty()) parts.clear();
    return parts;
}

// Which characters a backslash makes literal. Inside struct values braces are escapable too, because the
// struct splitter counts them; at the top level MaterialX defines only "\," "\;" and "\\".
bool escapable(char c, bool inStruct) {
    return c == ',' || c == ';' || c == '\\' || (inStruct && (c == '{' || c == '}'));
}

std::string unescape(std::string_view raw, bool inStruct, bool commasEscapable) {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        char c = raw[i];
        // A backslash before anything else stays, so Windows paths ("C:\dir") survive unchanged.
        if (c == '\\' && i + 1 < raw.size() && escapable(raw[i + 1], inStruct) &&
            (commasEscapable || raw[i + 1] != ',')) {
            out += raw[++i];
        } else {
            out += c;
        }
    }
    return out;
}

std::vector<std::string> splitItems(std::string_view text, bool inStruct) {
    std::vector<std::string> items;
    Span all = trim(Span{text, 0});
    if (all.text.empty()) return items;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= all.text.size(); ++i) {
        if (i + 1 < all.text.size() && all.text[i] == '\\') {
            ++i;  // the escaped character never separates
            continue;
        }
        if (i >= all.text.size() || all.text[i] == ',') {
            Span item = trim(all.sub(start, i - start));
            items.push_back(unescape(item.text, inStruct, true));
            start = i + 1;
        }
    }
    return items;
}

void appendEscaped(std::string& out, std::string_view text, bool inStruct, bool escapeCommas) {
    for (char c : text) {
        if (escapable(c, inStruct) && (escapeCommas || c != ',')) out += '\\';
        out += c;
    }
}

enum class NumberStatus { Ok, NotNumber, Trailing, NotFinite, OutOfRange };

struct NumberRead {
    NumberStatus status;
    std::size_t consumed = 0;  // for Trailing: where the number ended
};

// from_chars rejects a leading '+', which C++ streams (the usual MaterialX readers) accept; allow it.
const char* skipPlus(const char* first, const char* last) {
    if (last - first > 1 && *first == '+' && (isDigit(first[1]) || first[1] == '.')) return first + 1;
    return first;
}

NumberRead readFloat(std::string_view s, float& out) {
    const char* begin = s.data();
    const char* last = begin + s.size();
    const char* first = skipPlus(begin, last);
    auto [ptr, ec] = std::from_chars(first, last, out, std::chars_format::general);
    if (ec == std::errc::invalid_argument) return {NumberStatus::NotNumber};
    if (ec == std::errc::result_out_of_range) {
        // Underflow is not an error a user cares about: "1e-50" is zero as a float. Overflow is.
        double wide = 0;
        auto [wptr, wec] = std::from_chars(first, last, wide, std::chars_format::general);
        if (wec != std::errc() || std::fabs(wide) >= 1.0) return {NumberStatus::OutOfRange};
        out = static_cast<float>(wide);
        ptr = wptr;
    }
    if (!std::isfinite(out)) return {NumberStatus::NotFinite};
    if (ptr != last) return {NumberStatus::Trailing, static_cast<std::size_t>(ptr - begin)};
    return {NumberStatus::Ok};
}

NumberRead readInteger(std::string_view s, int& out) {
    const char* begin = s.data();
    const char* last = begin + s.size();
    auto [ptr, ec] = std::from_chars(skipPlus(begin, last), last, out);
    if (ec == std::errc::invalid_argument) return {NumberStatus::NotNumber};
    if (ec == std::errc::result_out_of_range) return {NumberStatus::OutOfRange};
    if (ptr != last) return {NumberStatus::Trailing, static_cast<std::size_t>(ptr - begin)};
    return {NumberStatus::Ok};
}

// Digits enough to read back the same float, and no more.
void appendFloat(std::string& out, float f) {
    char buf[64];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, f);
    out.append(buf, ec == std::errc() ? ptr : buf);
}

void appendInteger(std::string& out, int i) {
    char buf[16];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, i);
    out.append(buf, ec == std::errc() ? ptr : buf);
}

class Parser {
public:
    explicit Parser(const TypeTable* types) : types_(types) {}

    std::optional<Value> parse(std::string_view type, Span text, int depth, bool inStruct) {
        if (std::optional<TypeKind> kind = builtinType(type)) return parseBuiltin(*kind, text, inStruct);
        if (const TypeDef* def = types_ ? types_->find(type) : nullptr) {
            if (def->members.empty()) return parseOpaque(*def, text);
            return parseStruct(*def, text, depth);
        }
        return fail("unknown type " + quote(type), text.offset);
    }

    std::optional<ValueError> error;

private:
    std::nullopt_t fail(std::string message, std::size_t offset) {
        error = ValueError{std::move(message), offset};
        return std::nullopt;
    }

    std::optional<Value> parseBuiltin(TypeKind kind, Span text, bool inStruct) {
        Value v;
        v.kind = kind;
        v.typeName = typeName(kind);
        // Outside a struct the text is taken as is; inside one, the struct syntax needed its separators
        // escaped and its surrounding spaces are layout.
        if (isStringLike(kind)) {
            v.strings.push_back(inStruct ? unescape(trim(text).text, true, false) : std::string(text.text));
            return v;
        }
        if (kind == TypeKind::StringArray || kind == TypeKind::GeomnameArray) {
            v.strings = splitItems(text.text, inStruct);
            return v;
        }
        const bool array = isArray(kind);
        const int width = floatComponents(kind) > 0 ? floatComponents(kind) : 1;
        // A scalar is not split by MaterialX at all: "0.5 0.25" is no float, whatever a stream would read.
        std::vector<Span> parts = array || width > 1 ? splitAtSeparators(text) : splitComponents(text);
        if (!array && parts.empty()) return fail(v.typeName + " value is empty", text.offset);
        if (!array && parts.size() > static_cast<std::size_t>(width))
            return fail(countMessage(v.typeName, width, parts.size()), parts[width].offset);
        const TypeKind element = arrayElement(kind);
        if (element != TypeKind::Integer && element != TypeKind::Boolean) v.floats.reserve(parts.size());
        for (std::size_t i = 0; i < parts.size(); ++i) {
            // What a message calls the component; only a failure spells it out.
            Subject subject{v.typeName, i, !array && width == 1};
            const Span& part = parts[i];
            if (part.text.empty()) return fail(subject.str() + " is empty", part.offset);
            bool ok = element == TypeKind::Integer   ? readIntegerInto(v, subject, part)
                      : element == TypeKind::Boolean ? readBooleanInto(v, subject, part)
                                                     : readFloatInto(v, subject, part);
            if (!ok) return std::nullopt;
        }
        if (!array && parts.size() < static_cast<std::size_t>(width))
            return fail(countMessage(v.typeName, width, parts.size()), text.end());
        if (array && parts.size() % static_cast<std::size_t>(width) != 0)
            return fail(v.typeName + " needs a multiple of " + std::to_string(width) + " components, got " +
                            std::to_string(parts.size()),
                        text.end());
        return v;
    }

    struct Subject {
        const std::string& typeName;
        std::size_t index;
        bool whole;  // a single-component type: the value is the component
        std::string str() const { return whole ? typeName : "component " + std::to_string(index + 1) + " of " + typeName; }
    };

    static std::string countMessage(const std::string& type, int width, std::size_t got) {
        return type + " needs " + std::to_string(width) + (width == 1 ? " component" : " components") +
               ", got " + std::to_string(got);
    }

    bool readFloatInto(Value& v, const Subject& subject, Span part) {
        float f = 0;
        NumberRead r = readFloat(part.text, f);
        switch (r.status) {
        case NumberStatus::Ok:
            v.floats.push_back(f);
            return true;
        case NumberStatus::NotNumber:
            fail(subject.str() + " is " + quote(part.text) + ", not a number", part.offset);
            return false;
        case NumberStatus::Trailing: {
            std::string_view rest = part.text.substr(r.consumed);
            fail(subject.str() + " is " + quote(part.text) + ", not a number: " + quote(rest) + " follows " +
                     quote(part.text.substr(0, r.consumed)),
                 part.offset + r.consumed);
            return false;
        }
        case NumberStatus::NotFinite:
            fail(subject.str() + " is " + quote(part.text) + ", not a finite number", part.offset);
            return false;
        case NumberStatus::OutOfRange:
            fail(subject.str() + " is " + quote(part.text) + ", too large for a 32-bit float", part.offset);
            return false;
        }
        return false;
    }

    bool readIntegerInto(Value& v, const Subject& subject, Span part) {
        int i = 0;
        NumberRead r = readInteger(part.text, i);
        if (r.status == NumberStatus::Ok) {
            v.integers.push_back(i);
            return true;
        }
        if (r.status == NumberStatus::OutOfRange)
            fail(subject.str() + " is " + quote(part.text) + ", out of range for a 32-bit integer", part.offset);
        else
            fail(subject.str() + " is " + quote(part.text) + ", not an integer",
                 part.offset + (r.status == NumberStatus::Trailing ? r.consumed : 0));
        return false;
    }

    bool readBooleanInto(Value& v, const Subject& subject, Span part) {
        // The spec allows exactly these two lower-case words; "True", "1" or "yes" are mistakes worth naming.
        if (part.text == "true" || part.text == "false") {
            v.integers.push_back(part.text == "true" ? 1 : 0);
            return true;
        }
        fail(subject.str() + " is 'true' or 'false', not " + quote(part.text), part.offset);
        return false;
    }

    std::optional<Value> parseOpaque(const TypeDef& def, Span text) {
        Span t = trim(text);
        if (!t.text.empty())
            return fail(def.name + " is a type without members, so it takes no value; got " + quote(t.text),
                        t.offset);
        Value v;
        v.kind = TypeKind::Opaque;
        v.typeName = def.name;
        return v;
    }

    std::optional<Value> parseStruct(const TypeDef& def, Span text, int depth) {
        Span t = trim(text);
        if (depth >= kMaxStructDepth)
            return fail("struct values nest deeper than " + std::to_string(kMaxStructDepth) + " levels",
                        t.offset);
        if (t.text.empty()) return fail(def.name + " value is empty", t.offset);
        if (t.text[0] != '{')
            return fail(def.name + " value must be written in braces, '{" + def.members[0].name +
                            "; ...}', not " + quote(t.text),
                        t.offset);

        // Members sit between the outer braces, separated by semicolons that are not inside nested braces
        // and not escaped.
        std::vector<Span> parts;
        std::size_t level = 0;
        std::size_t start = 1;
        std::size_t close = std::string_view::npos;
        for (std::size_t i = 0; i < t.text.size(); ++i) {
            char c = t.text[i];
            if (c == '\\') {
                ++i;
            } else if (c == '{') {
                ++level;
            } else if (c == '}') {
                if (--level == 0) {
                    close = i;
                    break;
                }
            } else if (c == ';' && level == 1) {
                parts.push_back(t.sub(start, i - start));
                start = i + 1;
            }
        }
        if (close == std::string_view::npos)
            return fail("the '{' of this " + def.name + " value is never closed", t.offset);
        if (close + 1 != t.text.size())
            return fail("unexpected " + quote(t.text.substr(close + 1)) + " after the " + def.name + " value",
                        t.offset + close + 1);
        Span last = t.sub(start, close - start);
        // "{}" has no members at all rather than one empty one.
        if (!parts.empty() || !trim(last).text.empty()) parts.push_back(last);
        // The specification's own example writes a nested two-float struct as "{0.0,1.0}". When every member
        // is a single number the commas cannot be misread, so that spelling is accepted too.
        if (parts.size() == 1 && def.members.size() > 1 && allSingleNumbers(def)) {
            std::vector<Span> commaParts = splitComponents(parts[0]);
            if (commaParts.size() == def.members.size()) parts = std::move(commaParts);
        }

        if (parts.size() != def.members.size()) {
            std::size_t at = parts.size() > def.members.size() ? trim(parts[def.members.size()]).offset
                                                               : t.offset + close;
            return fail(def.name + " needs " + std::to_string(def.members.size()) +
                            (def.members.size() == 1 ? " member" : " members") + ", got " +
                            std::to_string(parts.size()),
                        at);
        }

        Value v;
        v.kind = TypeKind::Struct;
        v.typeName = def.name;
        for (std::size_t i = 0; i < parts.size(); ++i) {
            const TypeMember& m = def.members[i];
            std::optional<Value> mv = parse(m.type, parts[i], depth + 1, true);
            if (!mv) {
                error->message = "member '" + m.name + "' (" + m.type + ") of " + def.name + ": " + error->message;
                return std::nullopt;
            }
            v.members.push_back(std::move(*mv));
        }
        return v;
    }

    static bool allSingleNumbers(const TypeDef& def) {
        for (const TypeMember& m : def.members) {
            std::optional<TypeKind> kind = builtinType(m.type);
            if (!kind || (*kind != TypeKind::Float && *kind != TypeKind::Integer && *kind != TypeKind::Boolean))
                return false;
        }
        return true;
    }

    const TypeTable* types_;
};

void appendValue(std::string& out, const Value& v, bool inStruct) {
    if (v.kind == TypeKind::Struct) {
        out += '{';
        for (std::size_t i = 0; i < v.members.size(); ++i) {
            if (i) out += "; ";
            appendValue(out, v.members[i], true);
        }
        out += '}';
        return;
    }
    if (isStringLike(v.kind)) {
        if (v.strings.empty()) return;
        if (inStruct)
            appendEscaped(out, v.strings.front(), true, false);
        else
            out += v.strings.front();
        return;
    }
    if (v.kind == TypeKind::StringArray || v.kind == TypeKind::GeomnameArray) {
        for (std::size_t i = 0; i < v.strings.size(); ++i) {
            if (i) out += ", ";
            appendEscaped(out, v.strings[i], inStruct, true);
        }
        return;
    }
    const TypeKind element = arrayElement(v.kind);
    if (element == TypeKind::Integer || element == TypeKind::Boolean) {
        for (std::size_t i = 0; i < v.integers.size(); ++i) {
            if (i) out += ", ";
            if (element == TypeKind::Boolean)
                out += v.integers[i] ? "true" : "false";
            else
                appendInteger(out, v.integers[i]);
        }
        return;
    }
    for (std::size_t i = 0; i < v.floats.size(); ++i) {
        if (i) out += ", ";
        appendFloat(out, v.floats[i]);
    }
}

}  // namespace

bool Value::operator==(const Value& other) const {
    return kind == other.kind && typeName == other.typeName && floats == other.floats &&
           integers == other.integers && strings == other.strings && members == other.members;
}

ValueResult parseValue(std::string_view typeName, std::string_view text, const TypeTable* types) {
    Parser parser(types);
    ValueResult result;
    result.value = parser.parse(typeName, Span{text, 0}, 0, false);
    if (!result.value) result.error = std::move(parser.error);
    return result;
}

std::string formatValue(const Value& value) {
    std::string out;
    appendValue(out, value, false);
    return out;
}

std::vector<std::string> splitStringArray(std::string_view text) { return splitItems(text, false); }

}  // namespace mxkit
