#include <doctest/doctest.h>

#include <cstring>
#include <string>
#include <vector>

#include "mxkit/model/types.h"
#include "mxkit/model/value.h"

using namespace mxkit;

namespace {

Value parsed(std::string_view type, std::string_view text, const TypeTable* types = nullptr) {
    ValueResult r = parseValue(type, text, types);
    INFO("parsing ", type, " '", text, "'");
    if (r.error) INFO("error: ", r.error->message);
    REQUIRE(r);
    CHECK_FALSE(r.error);
    return *r.value;
}

ValueError failure(std::string_view type, std::string_view text, const TypeTable* types = nullptr) {
    ValueResult r = parseValue(type, text, types);
    INFO("parsing ", type, " '", text, "'");
    REQUIRE_FALSE(r);
    REQUIRE(r.error);
    return *r.error;
}

TypeDef typeDef(std::string name, std::vector<TypeMember> members) {
    TypeDef def;
    def.name = std::move(name);
    def.semantic = "default";
    def.members = std::move(members);
    return def;
}

// The <typedef>s of the specification's custom data type example.
TypeTable exampleTypes() {
    TypeTable types;
    types.add(typeDef("texcoord_struct", {{"s", "float", "0.0"}, {"t", "float", "0.0"}}));
    types.add(typeDef("exampletype", {{"id", "integer", "2"},
                                      {"compclr", "color3", "0.2,0.4,0.6"},
                                      {"objects", "stringarray", "whiz,bang"},
                                      {"minvec", "texcoord_struct", "{0.2,0.2}"},
                                      {"maxvec", "vector2", "0.5,0.7"}}));
    types.add(typeDef("surfaceshader", {}));
    return types;
}

}  // namespace

TEST_CASE("built-in type names map to kinds and back") {
    const std::vector<std::pair<const char*, TypeKind>> names = {
        {"integer", TypeKind::Integer},         {"boolean", TypeKind::Boolean},
        {"float", TypeKind::Float},             {"color3", TypeKind::Color3},
        {"color4", TypeKind::Color4},           {"vector2", TypeKind::Vector2},
        {"vector3", TypeKind::Vector3},         {"vector4", TypeKind::Vector4},
        {"matrix33", TypeKind::Matrix33},       {"matrix44", TypeKind::Matrix44},
        {"string", TypeKind::String},           {"filename", TypeKind::Filename},
        {"geomname", TypeKind::Geomname},       {"integerarray", TypeKind::IntegerArray},
        {"booleanarray", TypeKind::BooleanArray}, {"floatarray", TypeKind::FloatArray},
        {"color3array", TypeKind::Color3Array}, {"color4array", TypeKind::Color4Array},
        {"vector2array", TypeKind::Vector2Array}, {"vector3array", TypeKind::Vector3Array},
        {"vector4array", TypeKind::Vector4Array}, {"stringarray", TypeKind::StringArray},
        {"geomnamearray", TypeKind::GeomnameArray},
    };
    for (const auto& [name, kind] : names) {
        std::string spelled = name;
        CAPTURE(spelled);
        REQUIRE(builtinType(name));
        CHECK(*builtinType(name) == kind);
        CHECK(std::strcmp(typeName(kind), name) == 0);
    }
    // Shader, closure and material types come from <typedef>s in the libraries, not from the spec's list.
    CHECK_FALSE(builtinType("surfaceshader"));
    CHECK_FALSE(builtinType("BSDF"));
    CHECK_FALSE(builtinType("material"));
    CHECK_FALSE(builtinType("Float"));
    CHECK_FALSE(builtinType(""));
}

TEST_CASE("type properties") {
    CHECK(isArray(TypeKind::Color3Array));
    CHECK(isArray(TypeKind::StringArray));
    CHECK_FALSE(isArray(TypeKind::Color3));
    CHECK_FALSE(isArray(TypeKind::Struct));
    CHECK(arrayElement(TypeKind::FloatArray) == TypeKind::Float);
    CHECK(arrayElement(TypeKind::Vector4Array) == TypeKind::Vector4);
    CHECK(arrayElement(TypeKind::GeomnameArray) == TypeKind::Geomname);
    CHECK(arrayElement(TypeKind::Matrix33) == TypeKind::Matrix33);
    CHECK(floatComponents(TypeKind::Float) == 1);
    CHECK(floatComponents(TypeKind::Vector2) == 2);
    CHECK(floatComponents(TypeKind::Color3) == 3);
    CHECK(floatComponents(TypeKind::Color4) == 4);
    CHECK(floatComponents(TypeKind::Matrix33) == 9);
    CHECK(floatComponents(TypeKind::Matrix44) == 16);
    CHECK(floatComponents(TypeKind::Color3Array) == 3);
    CHECK(floatComponents(TypeKind::Integer) == 0);
    CHECK(floatComponents(TypeKind::String) == 0);
    CHECK(isStringLike(TypeKind::Filename));
    CHECK(isStringLike(TypeKind::Geomname));
    CHECK_FALSE(isStringLike(TypeKind::StringArray));
}

TEST_CASE("type table adds, replaces and finds") {
    TypeTable types;
    CHECK(types.add(typeDef("a", {})));
    CHECK(types.add(typeDef("b", {{"x", "float", ""}})));
    CHECK_FALSE(types.add(typeDef("a", {{"y", "integer", ""}})));
    REQUIRE(types.all().size() == 2);
    REQUIRE(types.find("a"));
    REQUIRE(types.find("a")->members.size() == 1);
    CHECK(types.find("a")->members[0].name == "y");
    CHECK_FALSE(types.find("c"));
}

TEST_CASE("scalars") {
    CHECK(parsed("integer", "1").integers == std::vector<int>{1});
    CHECK(parsed("integer", "-3").integers == std::vector<int>{-3});
    CHECK(parsed("integer", " 42 ").integers == std::vector<int>{42});
    CHECK(parsed("boolean", "true").integers == std::vector<int>{1});
    CHECK(parsed("boolean", "false").integers == std::vector<int>{0});
    CHECK(parsed("float", "1.0").floats == std::vector<float>{1.0f});
    CHECK(parsed("float", ".5").floats == std::vector<float>{0.5f});
    CHECK(parsed("float", "-2e-3").floats == std::vector<float>{-2e-3f});
    CHECK(parsed("float", "1").floats == std::vector<float>{1.0f});
    CHECK(parsed("float", "+0.25").floats == std::vector<float>{0.25f});
    CHECK(parsed("float", "1.").floats == std::vector<float>{1.0f});
    // Below the smallest float is zero, not an error.
    CHECK(parsed("float", "1e-60").floats == std::vector<float>{0.0f});
    Value f = parsed("float", "0.1");
    CHECK(f.kind == TypeKind::Float);
    CHECK(f.typeName == "float");
    CHECK(f.integers.empty());
    CHECK(f.strings.empty());
}

TEST_CASE("vectors, colors and matrices") {
    Value c = parsed("color3", "0.1,0.2,0.3");
    CHECK(c.kind == TypeKind::Color3);
    CHECK(c.floats == std::vector<float>{0.1f, 0.2f, 0.3f});
    CHECK(parsed("color3", "0.1, 0.2, 0.3") == c);
    CHECK(parsed("color3", " 0.1 ,\t0.2 ,\n0.3 ") == c);
    CHECK(parsed("color4", "0.1,0.2,0.3,1.0").floats == std::vector<float>{0.1f, 0.2f, 0.3f, 1.0f});
    CHECK(parsed("vector2", "0.234,0.885").floats == std::vector<float>{0.234f, 0.885f});
    CHECK(parsed("vector3", "-0.13,12.883,91.7").floats == std::vector<float>{-0.13f, 12.883f, 91.7f});
    CHECK(parsed("vector4", "-0.13,12.883,91.7,1.0").floats.size() == 4);
    Value m3 = parsed("matrix33", "1,0,0, 0,1,0, 0,0,1");
    CHECK(m3.floats == std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1});
    Value m4 = parsed("matrix44", "1,2,3,4, 5,6,7,8, 9,10,11,12, 13,14,15,16");
    REQUIRE(m4.floats.size() == 16);
    // Row-major: the second row starts at the fifth component.
    CHECK(m4.floats[4] == 5.0f);
    CHECK(m4.floats[15] == 16.0f);
}

TEST_CASE("components are separated by commas, spaces or both, as MaterialX's reader splits them") {
    Value v = parsed("vector2", "0.5, 0.25");
    CHECK(parsed("vector2", "0.5 0.25") == v);
    CHECK(parsed("vector2", "0.5,0.25") == v);
    CHECK(parsed("vector2", "0.5  ,  0.25") == v);
    // A run of separators is one separator, and separators at either end are dropped.
    CHECK(parsed("vector2", "0.5,,0.25") == v);
    CHECK(parsed("vector2", ", 0.5 , , 0.25 ,") == v);
    CHECK(parsed("color3", "1 0.5, 0").floats == std::vector<float>{1.0f, 0.5f, 0.0f});
    CHECK(parsed("matrix33", "1 0 0  0 1 0  0 0 1").floats == std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1});
    CHECK(parsed("integerarray", "1 2 3").integers == std::vector<int>{1, 2, 3});
    CHECK(parsed("booleanarray", "true false").integers == std::vector<int>{1, 0});
    CHECK(parsed("floatarray", "1, 2,").floats == std::vector<float>{1.0f, 2.0f});
    CHECK(parsed("floatarray", " , ").floats.empty());
    // Other whitespace does not separate, but is trimmed around a component.
    CHECK(parsed("vector2", "\t0.5,\n0.25\t") == v);
    CHECK_FALSE(parseValue("vector2", "0.5\t0.25"));
    // A scalar is not split: MaterialX reads it as one number.
    CHECK_FALSE(parseValue("float", "0.5 0.25"));
    CHECK_FALSE(parseValue("integer", "1 2"));
    // Strings, and the items of string arrays, keep their spaces.
    CHECK(parsed("string", "a b").strings == std::vector<std::string>{"a b"});
    CHECK(parsed("stringarray", "a b, c").strings == std::vector<std::string>{"a b", "c"});
}

TEST_CASE("strings are taken as is") {
    CHECK(parsed("string", "some text").strings == std::vector<std::string>{"some text"});
    CHECK(parsed("string", "  a, b; {c}  ").strings == std::vector<std::string>{"  a, b; {c}  "});
    CHECK(parsed("string", "").strings == std::vector<std::string>{""});
    CHECK(parsed("filename", "cmsscheme:myassetdiffuse.<UDIM>.tif?ver=current").strings ==
          std::vector<std::string>{"cmsscheme:myassetdiffuse.<UDIM>.tif?ver=current"});
    CHECK(parsed("geomname", "/a/b").kind == TypeKind::Geomname);
}

TEST_CASE("numeric arrays are flat comma lists") {
    CHECK(parsed("integerarray", "1,2,3,4,5").integers == std::vector<int>{1, 2, 3, 4, 5});
    CHECK(parsed("booleanarray", "true, false,true").integers == std::vector<int>{1, 0, 1});
    CHECK(parsed("floatarray", "1.0, 2.2, 3.3, 4.4, 5.5").floats ==
          std::vector<float>{1.0f, 2.2f, 3.3f, 4.4f, 5.5f});
    CHECK(parsed("color3array", ".1,.2,.3, .2,.3,.4, .3,.4,.5").floats.size() == 9);
    CHECK(parsed("color4array", ".1,.2,.3,1, .2,.3,.4,.98, .3,.4,.5,.9").floats.size() == 12);
    CHECK(parsed("vector2array", "0,.1, .4,.5, .9,1.0").floats.size() == 6);
    CHECK(parsed("vector3array", "-0.2,0.11,0.74, 5.1,-0.31,4.62").floats.size() == 6);
    CHECK(parsed("vector4array", "-0.2,0.11,0.74,1, 5.1,-0.31,4.62,1").floats.size() == 8);
    for (std::string type : {"integerarray", "booleanarray", "floatarray", "color3array", "vector4array",
                             "stringarray", "geomnamearray"}) {
        CAPTURE(type);
        Value empty = parsed(type, "");
        CHECK(empty.kind == *builtinType(type));
        CHECK(empty.floats.empty());
        CHECK(empty.integers.empty());
        CHECK(empty.strings.empty());
        CHECK(parsed(type, "  ") == empty);
    }
}

TEST_CASE("stringarray escapes") {
    CHECK(splitStringArray("hello, there, world") == std::vector<std::string>{"hello", "there", "world"});
    CHECK(splitStringArray("a\\,b, c") == std::vector<std::string>{"a,b", "c"});
    CHECK(splitStringArray("a\\;b") == std::vector<std::string>{"a;b"});
    CHECK(splitStringArray("a\\\\,b") == std::vector<std::string>{"a\\", "b"});
    CHECK(splitStringArray("a\\\\\\,b") == std::vector<std::string>{"a\\,b"});
    // A backslash before any other character is kept: Windows paths survive.
    CHECK(splitStringArray("C:\\dir\\file.png") == std::vector<std::string>{"C:\\dir\\file.png"});
    CHECK(splitStringArray("end\\") == std::vector<std::string>{"end\\"});
    CHECK(splitStringArray(" , ") == std::vector<std::string>{"", ""});
    CHECK(splitStringArray("a,") == std::vector<std::string>{"a", ""});
    CHECK(splitStringArray("").empty());
    CHECK(parsed("stringarray", "  x ,y  ").strings == std::vector<std::string>{"x", "y"});
    CHECK(parsed("geomnamearray", "/a,/b").strings == std::vector<std::string>{"/a", "/b"});

    Value v;
    v.kind = TypeKind::StringArray;
    v.typeName = "stringarray";
    v.strings = {"a,b", "c;d", "e\\f", "plain"};
    CHECK(formatValue(v) == "a\\,b, c\\;d, e\\\\f, plain");
    CHECK(parsed("stringarray", formatValue(v)) == v);
}

TEST_CASE("errors name the component, what it is, and where") {
    struct Case {
        const char* type;
        const char* text;
        const char* message;
        std::size_t offset;
    };
    const std::vector<Case> cases = {
        {"color3", "0.5, banana", "component 2 of color3 is 'banana', not a number", 5},
        {"color3", "0.5, 0.5", "color3 needs 3 components, got 2", 8},
        {"color3", "1,2,3,4", "color3 needs 3 components, got 4", 6},
        {"float", "1, 2", "float needs 1 component, got 2", 3},
        {"boolean", "yes", "boolean is 'true' or 'false', not 'yes'", 0},
        {"boolean", "True", "boolean is 'true' or 'false', not 'True'", 0},
        {"booleanarray", "true, 1", "component 2 of booleanarray is 'true' or 'false', not '1'", 6},
        {"colour3", "1,1,1", "unknown type 'colour3'", 0},
        {"vector3", "1,,2", "vector3 needs 3 components, got 2", 4},
        {"vector3", "1,\t,2", "component 2 of vector3 is empty", 3},
        {"float", "1.0x", "float is '1.0x', not a number: 'x' follows '1.0'", 3},
        {"vector2", " 1, 2 3", "vector2 needs 2 components, got 3", 6},
        {"vector2", "0.5\t0.5", "component 1 of vector2 is '0.5\t0.5', not a number: '\t0.5' follows '0.5'", 3},
        {"vector2", "0.5 x", "component 2 of vector2 is 'x', not a number", 4},
        {"vector2", "0.5 x, 1", "vector2 needs 2 components, got 3", 7},
        {"float", "0.5 0.5", "float is '0.5 0.5', not a number: ' 0.5' follows '0.5'", 3},
        {"float", ",0.5", "float needs 1 component, got 2", 1},
        {"matrix44", "1,0,0,0, 0,1,0,0, 0,0.5.0,1,0, 0,0,0,1", "component 10 of matrix44 is '0.5.0', not a number: '.0' follows '0.5'", 23},
        {"float", "", "float value is empty", 0},
        {"color4", "  ", "color4 value is empty", 0},
        {"float", "nan", "float is 'nan', not a finite number", 0},
        {"float", "inf", "float is 'inf', not a finite number", 0},
        {"float", "-infinity", "float is '-infinity', not a finite number", 0},
        {"float", "1e39", "float is '1e39', too large for a 32-bit float", 0},
        {"float", "0x10", "float is '0x10', not a number: 'x10' follows '0'", 1},
        {"float", "1,5", "float needs 1 component, got 2", 2},
        {"integer", "1.5", "integer is '1.5', not an integer", 1},
        {"integer", "abc", "integer is 'abc', not an integer", 0},
        {"integer", "99999999999", "integer is '99999999999', out of range for a 32-bit integer", 0},
        {"integerarray", "1, 2, x", "component 3 of integerarray is 'x', not an integer", 6},
        {"color3array", "1,2,3,4", "color3array needs a multiple of 3 components, got 4", 7},
        {"matrix33", "1,0,0, 0,1,0, 0,0", "matrix33 needs 9 components, got 8", 17},
        {"surfaceshader", "", "unknown type 'surfaceshader'", 0},
    };
    for (const Case& c : cases) {
        std::string type = c.type, text = c.text;
        CAPTURE(type);
        CAPTURE(text);
        ValueError e = failure(c.type, c.text);
        CHECK(e.message == c.message);
        CHECK(e.offset == c.offset);
    }
}

TEST_CASE("long components are quoted shortened") {
    std::string junk(1000, 'z');
    ValueError e = failure("float", junk);
    CHECK(e.message == "float is '" + std::string(37, 'z') + "...', not a number");
}

TEST_CASE("opaque types take no value") {
    TypeTable types = exampleTypes();
    Value v = parsed("surfaceshader", "", &types);
    CHECK(v.kind == TypeKind::Opaque);
    CHECK(v.typeName == "surfaceshader");
    CHECK(formatValue(v).empty());
    ValueError e = failure("surfaceshader", " 1.0", &types);
    CHECK(e.message == "surfaceshader is a type without members, so it takes no value; got '1.0'");
    CHECK(e.offset == 1);
}

TEST_CASE("struct values follow their typedef's members, nested") {
    TypeTable types = exampleTypes();
    Value v = parsed("exampletype", "{3; 0.18,0.2,0.11; foo,bar; {0.0,1.0}; 3.4,5.1}", &types);
    CHECK(v.kind == TypeKind::Struct);
    CHECK(v.typeName == "exampletype");
    REQUIRE(v.members.size() == 5);
    CHECK(v.members[0].kind == TypeKind::Integer);
    CHECK(v.members[0].integers == std::vector<int>{3});
    CHECK(v.members[1].floats == std::vector<float>{0.18f, 0.2f, 0.11f});
    CHECK(v.members[2].strings == std::vector<std::string>{"foo", "bar"});
    CHECK(v.members[3].kind == TypeKind::Struct);
    CHECK(v.members[3].typeName == "texcoord_struct");
    REQUIRE(v.members[3].members.size() == 2);
    CHECK(v.members[3].members[0].floats == std::vector<float>{0.0f});
    CHECK(v.members[3].members[1].floats == std::vector<float>{1.0f});
    CHECK(v.members[4].floats == std::vector<float>{3.4f, 5.1f});
    // The spec writes the nested value with a comma; the semicolon form is the same value.
    CHECK(parsed("exampletype", "{3; 0.18,0.2,0.11; foo,bar; {0.0;1.0}; 3.4,5.1}", &types) == v);
}

TEST_CASE("struct member values split at semicolons, not commas") {
    TypeTable types = exampleTypes();
    Value t = parsed("texcoord_struct", "{0.1;0.9}", &types);
    REQUIRE(t.members.size() == 2);
    CHECK(t.members[0].floats == std::vector<float>{0.1f});
    CHECK(t.members[1].floats == std::vector<float>{0.9f});
    CHECK(parsed("texcoord_struct", "  { 0.1 ; 0.9 }  ", &types) == t);
    // Commas stand in for semicolons only when all members are single numbers and the count fits.
    CHECK(parsed("texcoord_struct", "{0.1, 0.9}", &types) == t);
    CHECK(failure("texcoord_struct", "{0.1, 0.9, 1}", &types).message ==
          "texcoord_struct needs 2 members, got 1");
    TypeTable more = exampleTypes();
    more.add(typeDef("pair", {{"a", "float", ""}, {"b", "vector2", ""}}));
    CHECK(failure("pair", "{1,2,3}", &more).message == "pair needs 2 members, got 1");
}

TEST_CASE("struct errors name the member") {
    TypeTable types = exampleTypes();
    struct Case {
        const char* type;
        const char* text;
        const char* message;
        std::size_t offset;
    };
    const std::vector<Case> cases = {
        {"exampletype", "{x; 1,1,1; a; {1;2}; 1,2}", "member 'id' (integer) of exampletype: integer is 'x', not an integer", 1},
        {"exampletype", "{1; 1,1; a; {1;2}; 1,2}", "member 'compclr' (color3) of exampletype: color3 needs 3 components, got 2", 7},
        {"exampletype", "{1; 1,1,1; a; {1;oops}; 1,2}",
         "member 'minvec' (texcoord_struct) of exampletype: member 't' (float) of texcoord_struct: float is 'oops', not a number", 17},
        {"exampletype", "{1; 1,1,1; a; {1;2}}", "exampletype needs 5 members, got 4", 19},
        {"exampletype", "{1; 1,1,1; a; {1;2}; 1,2; 9}", "exampletype needs 5 members, got 6", 26},
        {"exampletype", "{}", "exampletype needs 5 members, got 0", 1},
        {"texcoord_struct", "0.1;0.2", "texcoord_struct value must be written in braces, '{s; ...}', not '0.1;0.2'", 0},
        {"texcoord_struct", "{0.1;0.2", "the '{' of this texcoord_struct value is never closed", 0},
        {"texcoord_struct", "{0.1;{0.2}", "the '{' of this texcoord_struct value is never closed", 0},
        {"texcoord_struct", "{0.1;0.2} x", "unexpected ' x' after the texcoord_struct value", 9},
        {"texcoord_struct", "", "texcoord_struct value is empty", 0},
        {"exampletype", "{1; 1,1,1; a; 5; 1,2}",
         "member 'minvec' (texcoord_struct) of exampletype: texcoord_struct value must be written in braces, '{s; ...}', not '5'", 14},
    };
    for (const Case& c : cases) {
        std::string text = c.text;
        CAPTURE(text);
        ValueError e = failure(c.type, c.text, &types);
        CHECK(e.message == c.message);
        CHECK(e.offset == c.offset);
    }
    // Without a table, custom types are unknown.
    CHECK(failure("texcoord_struct", "{1;2}").message == "unknown type 'texcoord_struct'");
}

TEST_CASE("a member of an undeclared type is reported inside its struct") {
    TypeTable types;
    types.add(typeDef("broken", {{"a", "float", ""}, {"b", "spectrum", ""}}));
    ValueError e = failure("broken", "{1; 2}", &types);
    CHECK(e.message == "member 'b' (spectrum) of broken: unknown type 'spectrum'");
    CHECK(e.offset == 3);
}

TEST_CASE("struct nesting is bounded") {
    // A type that contains itself would need infinitely many braces; hostile input supplies many.
    TypeTable types;
    types.add(typeDef("node", {{"next", "node", ""}}));
    std::string deep = std::string(100000, '{') + std::string(100000, '}');
    ValueError e = failure("node", deep, &types);
    CHECK(e.message.find("struct values nest deeper than 32 levels") != std::string::npos);
    CHECK(e.offset == 32);

    types.add(typeDef("leaf", {{"x", "integer", ""}}));
    types.add(typeDef("chain", {{"a", "leaf", ""}}));
    Value ok = parsed("chain", "{{7}}", &types);
    REQUIRE(ok.members.size() == 1);
    CHECK(ok.members[0].members[0].integers == std::vector<int>{7});
}

TEST_CASE("strings inside structs escape the struct syntax") {
    TypeTable types;
    types.add(typeDef("labelled", {{"label", "string", ""}, {"tags", "stringarray", ""}, {"w", "float", ""}}));
    Value v = parsed("labelled", "{ a\\;b\\} ; x\\,y, z\\; ; 1}", &types);
    REQUIRE(v.members.size() == 3);
    CHECK(v.members[0].strings == std::vector<std::string>{"a;b}"});
    CHECK(v.members[1].strings == std::vector<std::string>{"x,y", "z;"});
    CHECK(formatValue(v) == "{a\\;b\\}; x\\,y, z\\;; 1}");
    CHECK(parsed("labelled", formatValue(v), &types) == v);

    Value odd = v;
    odd.members[0].strings = {"{C:\\dir;x}"};
    odd.members[1].strings = {"{", "}", "a,b;c\\"};
    CHECK(parsed("labelled", formatValue(odd), &types) == odd);
}

TEST_CASE("formatting writes the document syntax") {
    CHECK(formatValue(parsed("color3", "0.5,0.5,0.5")) == "0.5, 0.5, 0.5");
    CHECK(formatValue(parsed("float", "1.0")) == "1");
    CHECK(formatValue(parsed("float", "0.1")) == "0.1");
    CHECK(formatValue(parsed("float", "-2e-3")) == "-0.002");
    CHECK(formatValue(parsed("float", "1e20")) == "1e+20");
    CHECK(formatValue(parsed("integer", "-17")) == "-17");
    CHECK(formatValue(parsed("boolean", "true")) == "true");
    CHECK(formatValue(parsed("booleanarray", "false,true")) == "false, true");
    CHECK(formatValue(parsed("integerarray", "")) == "");
    CHECK(formatValue(parsed("string", " keep  this ")) == " keep  this ");
    TypeTable types = exampleTypes();
    CHECK(formatValue(parsed("exampletype", "{3; 0.18,0.2,0.11; foo,bar; {0.0;1.0}; 3.4,5.1}", &types)) ==
          "{3; 0.18, 0.2, 0.11; foo, bar; {0; 1}; 3.4, 5.1}");
}

TEST_CASE("parse(format(v)) gives v back") {
    TypeTable types = exampleTypes();
    const std::vector<std::pair<const char*, const char*>> samples = {
        {"integer", "0"}, {"integer", "-2147483648"}, {"integer", "2147483647"},
        {"boolean", "false"}, {"float", "0.1"}, {"float", "3.14159265"}, {"float", "-0"},
        {"float", "1e-40"}, {"float", "3.4028235e38"}, {"float", "1.17549435e-38"}, {"float", "123456789"},
        {"color3", "0.18,0.2,0.11"}, {"color4", "0.1,0.2,0.3,0.4"}, {"vector2", "1e-7, 7e7"},
        {"vector3", "0.333333, 0.666667, 1"}, {"vector4", "1,2,3,4"},
        {"matrix33", "1,0,0, 0,1,0, 0.5,0.25,1"}, {"matrix44", "1,0,0,0, 0,1,0,0, 0,0,1,0, 0.1,0.2,0.3,1"},
        {"string", "a, b; c"}, {"filename", "textures/wood.<UDIM>.png"}, {"geomname", "/root/geo"},
        {"integerarray", "1,2,3"}, {"booleanarray", "true,false"}, {"floatarray", "0.1,0.2,0.3"},
        {"color3array", ".1,.2,.3, .2,.3,.4"}, {"color4array", "1,1,1,1"}, {"vector2array", "0,.1, .4,.5"},
        {"vector3array", "1,2,3"}, {"vector4array", ""}, {"stringarray", "a\\,b, c\\;d, e\\\\, f"},
        {"geomnamearray", "/a, /b"},
        {"exampletype", "{3; 0.18,0.2,0.11; foo,bar; {0.0;1.0}; 3.4,5.1}"},
        {"texcoord_struct", "{0.1;0.2}"}, {"surfaceshader", ""},
    };
    for (const auto& [typeText, valueText] : samples) {
        std::string type = typeText, text = valueText;
        CAPTURE(type);
        CAPTURE(text);
        Value v = parsed(type, text, &types);
        std::string written = formatValue(v);
        CAPTURE(written);
        CHECK(parsed(type, written, &types) == v);
    }
    // Many floats across magnitudes keep every bit through the shortest text.
    Value many;
    many.kind = TypeKind::FloatArray;
    many.typeName = "floatarray";
    float f = 1.0e-30f;
    for (int i = 0; i < 2000; ++i) {
        many.floats.push_back(f);
        many.floats.push_back(-f * 1.37f);
        f *= 1.0723f;
    }
    CHECK(parsed("floatarray", formatValue(many)) == many);
}

TEST_CASE("equality compares kind, type name and contents") {
    Value a = parsed("color3", "1,2,3");
    Value b = parsed("vector3", "1,2,3");
    CHECK(a.floats == b.floats);
    CHECK(a != b);
    Value c = a;
    c.typeName = "othername";
    CHECK(a != c);
    CHECK(parsed("color3", "1,2,3.5") != a);
    CHECK(parsed("color3", "1, 2, 3") == a);
    CHECK(parsed("integer", "1") != parsed("boolean", "true"));
    CHECK(parsed("stringarray", "a,b") != parsed("stringarray", "a,c"));
}

TEST_CASE("a type table in front of a fallback: its own definitions first, then the fallback's") {
    TypeTable libraryTypes = exampleTypes();
    TypeTable documentTypes(&libraryTypes);
    CHECK(documentTypes.find("texcoord_struct") == libraryTypes.find("texcoord_struct"));
    CHECK(documentTypes.all().empty());  // the fallback's are not copied in
    documentTypes.add(typeDef("texcoord_struct", {{"u", "float", "1.0"}}));
    REQUIRE(documentTypes.find("texcoord_struct"));
    CHECK(documentTypes.find("texcoord_struct")->members.front().name == "u");
    CHECK(libraryTypes.find("texcoord_struct")->members.front().name == "s");
    CHECK(documentTypes.find("nosuchtype") == nullptr);
    // A value of a struct type nested in a fallback type resolves through the document's table.
    CHECK(parseValue("exampletype", "{2;0.2,0.4,0.6;whiz,bang;{0.2};0.5,0.7}", &documentTypes));
    CHECK_FALSE(parseValue("exampletype", "{2;0.2,0.4,0.6;whiz,bang;{0.2,0.2};0.5,0.7}", &documentTypes));
}
