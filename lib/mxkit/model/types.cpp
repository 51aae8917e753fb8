#include "mxkit/model/types.h"

#include <array>
#include <utility>

namespace mxkit {

namespace {

struct BuiltinName {
    TypeKind kind;
    std::string_view name;  // a literal, so data() is NUL-terminated; a view so that lookups need no strlen
};

// One table serves both directions, so a name and its kind cannot drift apart.
constexpr std::array<BuiltinName, 23> kBuiltins{{
    {TypeKind::Integer, "integer"},
    {TypeKind::Boolean, "boolean"},
    {TypeKind::Float, "float"},
    {TypeKind::Color3, "color3"},
    {TypeKind::Color4, "color4"},
    {TypeKind::Vector2, "vector2"},
    {TypeKind::Vector3, "vector3"},
    {TypeKind::Vector4, "vector4"},
    {TypeKind::Matrix33, "matrix33"},
    {TypeKind::Matrix44, "matrix44"},
    {TypeKind::String, "string"},
    {TypeKind::Filename, "filename"},
    {TypeKind::Geomname, "geomname"},
    {TypeKind::IntegerArray, "integerarray"},
    {TypeKind::BooleanArray, "booleanarray"},
    {TypeKind::FloatArray, "floatarray"},
    {TypeKind::Color3Array, "color3array"},
    {TypeKind::Color4Array, "color4array"},
    {TypeKind::Vector2Array, "vector2array"},
    {TypeKind::Vector3Array, "vector3array"},
    {TypeKind::Vector4Array, "vector4array"},
    {TypeKind::StringArray, "stringarray"},
    {TypeKind::GeomnameArray, "geomnamearray"},
}};

}  // namespace

std::optional<TypeKind> builtinType(std::string_view name) {
    // The last character tells apart the names of one length (color3/color4, vector2/3/4), so that at
    // most one comparison reaches memcmp: the rules ask about a hundred thousand times in a corpus lint.
    if (name.empty()) return std::nullopt;
    for (const BuiltinName& b : kBuiltins)
        if (name.size() == b.name.size() && name.back() == b.name.back() && name == b.name) return b.kind;
    return std::nullopt;
}

const char* typeName(TypeKind kind) {
    for (const BuiltinName& b : kBuiltins)
        if (b.kind == kind) return b.name.data();
    // Struct and opaque types have no name of their own: the typedef gives it.
    return kind == TypeKind::Struct ? "struct" : "opaque";
}

bool isArray(TypeKind kind) {
    switch (kind) {
    case TypeKind::IntegerArray:
    case TypeKind::BooleanArray:
    case TypeKind::FloatArray:
    case TypeKind::Color3Array:
    case TypeKind::Color4Array:
    case TypeKind::Vector2Array:
    case TypeKind::Vector3Array:
    case TypeKind::Vector4Array:
    case TypeKind::StringArray:
    case TypeKind::GeomnameArray:
        return true;
    default:
        return false;
    }
}

TypeKind arrayElement(TypeKind kind) {
    switch (kind) {
    case TypeKind::IntegerArray: return TypeKind::Integer;
    case TypeKind::BooleanArray: return TypeKind::Boolean;
    case TypeKind::FloatArray: return TypeKind::Float;
    case TypeKind::Color3Array: return TypeKind::Color3;
    case TypeKind::Color4Array: return TypeKind::Color4;
    case TypeKind::Vector2Array: return TypeKind::Vector2;
    case TypeKind::Vector3Array: return TypeKind::Vector3;
    case TypeKind::Vector4Array: return TypeKind::Vector4;
    case TypeKind::StringArray: return TypeKind::String;
    case TypeKind::GeomnameArray: return TypeKind::Geomname;
    default: return kind;
    }
}

int floatComponents(TypeKind kind) {
    // An array holds values of its element type, so it counts per element.
    switch (arrayElement(kind)) {
    case TypeKind::Float: return 1;
    case TypeKind::Vector2: return 2;
    case TypeKind::Color3:
    case TypeKind::Vector3: return 3;
    case TypeKind::Color4:
    case TypeKind::Vector4: return 4;
    case TypeKind::Matrix33: return 9;
    case TypeKind::Matrix44: return 16;
    default: return 0;
    }
}

bool isStringLike(TypeKind kind) {
    return kind == TypeKind::String || kind == TypeKind::Filename || kind == TypeKind::Geomname;
}

bool TypeTable::add(TypeDef def) {
    for (TypeDef& existing : defs_) {
        if (existing.name == def.name) {
            existing = std::move(def);
            return false;
        }
    }
    defs_.push_back(std::move(def));
    return true;
}

const TypeDef* TypeTable::find(std::string_view name) const {
    for (const TypeDef& def : defs_)
        if (def.name == name) return &def;
    return fallback_ ? fallback_->find(name) : nullptr;
}

}  // namespace mxkit
