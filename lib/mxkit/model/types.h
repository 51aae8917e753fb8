#pragma once
// The MaterialX data types: the built-in ones of the specification and custom ones from <typedef>.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/source_location.h"

namespace mxkit {

enum class TypeKind {
    Integer, Boolean, Float,
    Color3, Color4, Vector2, Vector3, Vector4,
    Matrix33, Matrix44,
    String, Filename, Geomname,
    IntegerArray, BooleanArray, FloatArray,
    Color3Array, Color4Array, Vector2Array, Vector3Array, Vector4Array,
    StringArray, GeomnameArray,
    Struct,  // a <typedef> with <member>s: values are "{m1; m2; ...}"
    Opaque,  // a <typedef> without members (shader and closure types, blind data): no value can be written
};

// The built-in type with this name ("color3", "floatarray"), or nothing.
std::optional<TypeKind> builtinType(std::string_view typeName);
const char* typeName(TypeKind kind);

bool isArray(TypeKind kind);
// Element type of an array type (FloatArray -> Float); the kind itself otherwise.
TypeKind arrayElement(TypeKind kind);
// Floats per value: 1 for float, 3 for color3, 16 for matrix44; 0 for non-float kinds.
int floatComponents(TypeKind kind);
bool isStringLike(TypeKind kind);  // string, filename, geomname

struct TypeMember {
    std::string name;
    std::string type;
    std::string value;  // default value as written
};

struct TypeDef {
    std::string name;
    std::string semantic;  // "default" when not given
    std::string inherit;
    std::vector<TypeMember> members;
    SourceLocation location;
};

// The custom types a document (and its libraries) declare; built-in types need no entry.
class TypeTable {
public:
    // `fallback` (which must outlive this table) answers for the names this one has none of: a document's
    // types in front of its libraries', without copying the libraries' into every document's table.
    explicit TypeTable(const TypeTable* fallback = nullptr) : fallback_(fallback) {}
    // Adds or replaces a definition; returns false when one of that name was already present.
    bool add(TypeDef def);
    const TypeDef* find(std::string_view typeName) const;
    // This table's own definitions, not the fallback's.
    const std::vector<TypeDef>& all() const { return defs_; }

private:
    std::vector<TypeDef> defs_;
    const TypeTable* fallback_;
};

}  // namespace mxkit
