// indexDocument: the definition records of a document's top-level elements, made once per document.
#include <doctest/doctest.h>

#include <string>

#include "mxkit/io/reader.h"
#include "mxkit/library/document_index.h"

using namespace mxkit;

namespace {

Document read(const std::string& body, const std::string& rootAttributes = "") {
    ReadResult r = readDocumentFromString(
        "<materialx version=\"1.39\" xmlns:xi=\"http://www.w3.org/2001/XInclude\"" + rootAttributes + ">" + body +
            "</materialx>",
        "index.mtlx");
    REQUIRE(r.document);
    return std::move(*r.document);
}

}  // namespace

TEST_CASE("indexDocument: one entry per top-level element, includes and comments left out, in order") {
    Document doc = read(
        "<!-- a comment -->"
        "<typedef name=\"pair\"><member name=\"a\" type=\"float\" value=\"1\"/></typedef>"
        "<xi:include href=\"other.mtlx\"/>"
        "<nodedef name=\"ND_n_float\" node=\"n\" version=\"2\" isdefaultversion=\"true\" target=\"cpu\">"
        "  <input name=\"in\" type=\"float\"/><token name=\"t\" type=\"string\"/><output name=\"out\" type=\"float\"/>"
        "</nodedef>"
        "<implementation name=\"IM_n_float\" nodedef=\"ND_n_float\" target=\"cpu\"/>"
        "<nodegraph name=\"NG_n_float\" nodedef=\"ND_n_float\"/>"
        "<nodegraph name=\"NG_free\"/>"
        "<targetdef name=\"cpu2\" inherit=\"cpu\"/>"
        "<look/>");
    auto index = indexDocument(doc);
    REQUIRE(index->entries.size() == 7);
    const auto& e = index->entries;
    CHECK(e[0].name == "pair");
    REQUIRE(e[0].typeDef);
    CHECK(e[0].typeDef->members.size() == 1);
    CHECK(e[0].typeDef->semantic == "default");

    CHECK(e[1].name == "ND_n_float");
    REQUIRE(e[1].nodedef);
    const NodeDef& nd = *e[1].nodedef;
    CHECK(nd.element == e[1].element);
    CHECK(nd.node == "n");
    CHECK(nd.type == "float");
    CHECK(nd.version == "2");
    CHECK(nd.isDefaultVersion);
    CHECK(nd.target == "cpu");
    REQUIRE(nd.inputs.size() == 2);  // inputs and tokens, in order
    CHECK(nd.inputs[1].name == "t");
    CHECK(nd.outputs.size() == 1);

    REQUIRE(e[2].implementation);
    CHECK(e[2].implementation->kind == ImplementationDef::Kind::Implementation);
    CHECK(e[2].implementation->nodedef == "ND_n_float");
    REQUIRE(e[3].implementation);
    CHECK(e[3].implementation->kind == ImplementationDef::Kind::NodeGraph);
    // A nodegraph without nodedef= implements nothing: named, but no record.
    CHECK(e[4].name == "NG_free");
    CHECK_FALSE(e[4].implementation);
    CHECK(e[5].targetDef);
    CHECK(e[5].targetInherit == "cpu");
    // An unnamed element is listed too, with no name.
    CHECK(e[6].name.empty());
    CHECK(e[6].element->is("look"));
}

TEST_CASE("indexDocument: the document's namespace qualifies names, node categories and references") {
    Document doc = read(
        "<nodedef name=\"ND_m\" node=\"m\" inherit=\"ND_base\"><output name=\"out\" type=\"color3\"/></nodedef>"
        "<nodedef name=\"other:ND_q\" node=\"q\"><output name=\"out\" type=\"float\"/></nodedef>"
        "<implementation name=\"IM_m\" nodedef=\"ND_m\"/>"
        "<nodedef name=\"ND_legacy\" node=\"legacy\" type=\"vector3\"/>"
        "<nodedef name=\"studio:ND_r\" node=\"studio:r\"><output name=\"out\" type=\"float\"/></nodedef>",
        " namespace=\"studio\"");
    auto index = indexDocument(doc);
    REQUIRE(index->entries.size() == 5);
    CHECK(index->entries[4].name == "studio:ND_r");
    CHECK(index->entries[4].nodedef->node == "studio:r");
    CHECK(index->entries[0].name == "studio:ND_m");
    CHECK(index->entries[0].nodedef->node == "studio:m");
    CHECK(index->entries[0].nodedef->inherit == "studio:ND_base");
    // Qualified as MaterialX's importLibrary renames an imported element (getQualifiedName): a name prefixed
    // by another namespace is qualified again, one prefixed by its own is left as written.
    CHECK(index->entries[1].name == "studio:other:ND_q");
    CHECK(index->entries[2].implementation->nodedef == "studio:ND_m");
    // Before 1.38 a nodedef could give its single output's type on itself.
    const NodeDef& legacy = *index->entries[3].nodedef;
    REQUIRE(legacy.outputs.size() == 1);
    CHECK(legacy.outputs[0].name == "out");
    CHECK(legacy.type == "vector3");
}

TEST_CASE("indexDocument: an element's own namespace qualifies it, before the root's") {
    // The shape an XInclude of a namespaced document leaves: its elements carry the included root's namespace.
    Document doc = read(
        "<nodedef name=\"ND_a\" node=\"a\" namespace=\"inc\"><output name=\"out\" type=\"float\"/></nodedef>"
        "<nodegraph name=\"NG_a\" nodedef=\"ND_a\" namespace=\"inc\"/>"
        "<nodedef name=\"ND_b\" node=\"b\"><output name=\"out\" type=\"float\"/></nodedef>",
        " namespace=\"top\"");
    auto index = indexDocument(doc);
    REQUIRE(index->entries.size() == 3);
    CHECK(index->entries[0].name == "inc:ND_a");
    CHECK(index->entries[0].nodedef->node == "inc:a");
    CHECK(index->entries[1].implementation->nodedef == "inc:ND_a");
    CHECK(index->entries[2].name == "top:ND_b");
    CHECK(index->entries[2].nodedef->node == "top:b");
}
