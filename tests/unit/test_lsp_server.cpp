// The language server's protocol handling (lsp/server.h), in process: the lifecycle and its error codes,
// diagnostics from the editor's text, the debounce of changes, and bad params answered rather than fatal.
// tests/cli/test_mxlint_lsp.sh drives the same over stdio against mxlint --lsp.

#include <doctest/doctest.h>

#include <vector>

#include "mxkit/lsp/code_actions.h"
#include "mxkit/lsp/server.h"
#include "temp_tree.h"

using namespace mxkit;
using namespace mxkit::lsp;
using nlohmann::json;

namespace {

const char* kMisnamed = R"(<?xml version="1.0"?>
<materialx version="1.39">
  <nodedef name="ND_fixme_boolean4" node="fixme">
    <input name="in" type="float" value="0.5"/>
    <output name="out" type="float"/>
  </nodedef>
</materialx>
)";

struct Session {
    std::vector<json> sent;
    Server server;
    explicit Session(std::chrono::milliseconds debounce = std::chrono::milliseconds(200))
        : server(options(debounce), [this](const json& m) { sent.push_back(m); }) {}
    static ServerOptions options(std::chrono::milliseconds debounce) {
        ServerOptions o;
        o.lint.useConfig = false;
        o.debounce = debounce;
        return o;
    }
    void send(json message) {
        message["jsonrpc"] = "2.0";
        Incoming in;
        in.message = std::move(message);
        server.receive(in);
    }
    json request(int id, const std::string& method, json params = json::object()) {
        sent.clear();
        send({{"id", id}, {"method", method}, {"params", std::move(params)}});
        for (const json& m : sent)
            if (m.contains("id") && m["id"] == id) return m;
        return nullptr;
    }
    std::vector<json> published() const {
        std::vector<json> out;
        for (const json& m : sent)
            if (m.value("method", "") == "textDocument/publishDiagnostics") out.push_back(m["params"]);
        return out;
    }
};

}  // namespace

TEST_CASE("lsp server: requests before initialize are refused, unknown methods are not found") {
    Session s;
    CHECK(s.request(1, "textDocument/hover")["error"]["code"] == -32002);
    CHECK(s.request(2, "shutdown")["error"]["code"] == -32002);
    json init = s.request(3, "initialize", {{"capabilities", json::object()}});
    CHECK(init["result"]["capabilities"]["positionEncoding"] == "utf-16");
    CHECK(init["result"]["capabilities"]["textDocumentSync"]["change"] == 1);
    CHECK(init["result"]["capabilities"]["hoverProvider"] == true);
    CHECK(init["result"]["capabilities"]["definitionProvider"] == true);
    CHECK(init["result"]["capabilities"].contains("codeActionProvider"));
    CHECK(s.request(4, "initialize")["error"]["code"] == -32602);
    CHECK(s.request(5, "workspace/symbol")["error"]["code"] == -32601);
    CHECK(s.request(6, "$/something")["error"]["code"] == -32601);
    // An unknown notification gets no answer at all.
    s.sent.clear();
    s.send({{"method", "workspace/didChangeConfiguration"}, {"params", json::object()}});
    CHECK(s.sent.empty());
    // Bad params are an error response, not the end of the server.
    CHECK(s.request(7, "textDocument/hover", {{"textDocument", {{"uri", "file:///x.mtlx"}}}})["error"]["code"] == -32602);
    CHECK(s.request(8, "textDocument/hover", {{"textDocument", {{"uri", 5}}}, {"position", {{"line", 0}, {"character", 0}}}})["error"]["code"] == -32602);
    CHECK(s.request(9, "textDocument/definition", {{"textDocument", {{"uri", "file:///x.mtlx"}}}, {"position", {{"line", -1}, {"character", 0}}}})["error"]["code"] == -32602);
    // What is no JSON-RPC message is an InvalidRequest, with the id when there is one.
    s.sent.clear();
    Incoming array;
    array.message = json::array({1, 2});
    s.server.receive(array);
    REQUIRE(s.sent.size() == 1);
    CHECK(s.sent[0]["error"]["code"] == -32600);
    s.sent.clear();
    Incoming body;
    body.kind = Incoming::Kind::BadBody;
    body.error = "the message body is not JSON";
    s.server.receive(body);
    REQUIRE(s.sent.size() == 1);
    CHECK(s.sent[0]["error"]["code"] == -32700);
    CHECK(s.sent[0]["id"].is_null());
}

TEST_CASE("lsp server: shutdown then exit is exit code 0, exit alone 1, and nothing is served after shutdown") {
    {
        Session s;
        s.request(1, "initialize");
        CHECK(s.request(2, "shutdown")["result"].is_null());
        CHECK(s.request(3, "textDocument/hover")["error"]["code"] == -32600);
        CHECK_FALSE(s.server.exited());
        s.send({{"method", "exit"}});
        CHECK(s.server.exited());
        CHECK(s.server.exitCode() == 0);
    }
    {
        Session s;
        s.request(1, "initialize");
        s.send({{"method", "exit"}});
        CHECK(s.server.exited());
        CHECK(s.server.exitCode() == 1);
    }
}

TEST_CASE("lsp server: the editor's text is linted, and changes only once they settle, at their latest version") {
    mxkit_test::TempTree tree;
    std::string uri = "file://" + (tree.root() / "lib_defs.mtlx").string();  // a path without characters to encode
    Session s;
    s.request(1, "initialize", {{"rootUri", "file://" + tree.root().string()}});
    s.sent.clear();
    // The file does not exist on disk: its text is the editor's.
    s.send({{"method", "textDocument/didOpen"},
            {"params", {{"textDocument", {{"uri", uri}, {"languageId", "mtlx"}, {"version", 1}, {"text", kMisnamed}}}}}});
    std::vector<json> published = s.published();
    REQUIRE(published.size() == 1);
    CHECK(published[0]["uri"] == uri);
    CHECK(published[0]["version"] == 1);
    json naming;
    for (const json& d : published[0]["diagnostics"])
        if (d["code"] == "naming/nodedef") naming = d;
    REQUIRE(naming.is_object());
    CHECK(naming["range"] == json{{"start", {{"line", 2}, {"character", 11}}}, {"end", {{"line", 2}, {"character", 35}}}});
    CHECK(naming["source"] == "mxlint");
    CHECK(naming["data"]["fixable"] == true);

    // Two quick changes: nothing is linted before the debounce has passed since the last, then once.
    s.sent.clear();
    std::string fixed = kMisnamed;
    fixed.replace(fixed.find("ND_fixme_boolean4"), 17, "ND_fixme_float");
    auto start = Server::Clock::now();
    s.send({{"method", "textDocument/didChange"},
            {"params", {{"textDocument", {{"uri", uri}, {"version", 2}}}, {"contentChanges", {{{"text", "<materialx"}}}}}}});
    s.send({{"method", "textDocument/didChange"},
            {"params", {{"textDocument", {{"uri", uri}, {"version", 3}}}, {"contentChanges", {{{"text", fixed}}}}}}});
    std::optional<Server::Clock::time_point> next = s.server.lintSettled(start);
    CHECK(s.published().empty());
    REQUIRE(next);
    CHECK(*next >= start + std::chrono::milliseconds(200));
    CHECK(s.server.lintSettled(*next) == std::nullopt);
    published = s.published();
    REQUIRE(published.size() == 1);
    CHECK(published[0]["version"] == 3);
    CHECK(published[0]["diagnostics"].empty());

    // Closing clears the document's diagnostics.
    s.sent.clear();
    s.send({{"method", "textDocument/didClose"}, {"params", {{"textDocument", {{"uri", uri}}}}}});
    published = s.published();
    REQUIRE(published.size() == 1);
    CHECK(published[0]["diagnostics"].empty());
}

TEST_CASE("lsp server: quick fixes for a misnamed nodedef and a legacy document, from the editor's text") {
    mxkit_test::TempTree tree;
    Session s;
    s.request(1, "initialize", {{"rootUri", "file://" + tree.root().string()}});
    // On disk the file is something else: the fix is worked out on the editor's text.
    tree.write("a.mtlx", "<materialx version=\"1.39\"/>\n");
    std::string uri = "file://" + (tree.root() / "a.mtlx").string();
    s.send({{"method", "textDocument/didOpen"}, {"params", {{"textDocument", {{"uri", uri}, {"version", 1}, {"text", kMisnamed}}}}}});
    json range{{"start", {{"line", 2}, {"character", 20}}}, {"end", {{"line", 2}, {"character", 20}}}};
    json actions = s.request(2, "textDocument/codeAction", {{"textDocument", {{"uri", uri}}}, {"range", range}})["result"];
    REQUIRE(actions.size() == 1);
    CHECK(actions[0]["title"] == "Rename ND_fixme_boolean4 to ND_fixme_float");
    json edits = actions[0]["edit"]["changes"][uri];
    REQUIRE(edits.size() == 1);
    CHECK(edits[0]["range"] == json{{"start", {{"line", 2}, {"character", 26}}}, {"end", {{"line", 2}, {"character", 34}}}});
    CHECK(edits[0]["newText"] == "float");

    std::string legacy = "<?xml version=\"1.0\"?>\n<materialx version=\"1.38\">\n  <nodegraph name=\"g\">\n"
                         "    <constant name=\"c\" type=\"float\"/>\n    <output name=\"out\" type=\"float\" nodename=\"c\"/>\n"
                         "  </nodegraph>\n</materialx>\n";
    std::string old = "file://" + (tree.root() / "old.mtlx").string();
    s.send({{"method", "textDocument/didOpen"}, {"params", {{"textDocument", {{"uri", old}, {"version", 1}, {"text", legacy}}}}}});
    json whole{{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", 9}, {"character", 0}}}};
    actions = s.request(3, "textDocument/codeAction", {{"textDocument", {{"uri", old}}}, {"range", whole}})["result"];
    REQUIRE(actions.size() == 1);
    CHECK(actions[0]["title"] == "Upgrade the document to MaterialX 1.39");
    // The document as the writer writes the upgraded model: version="1.38" becomes "1.39", line by line.
    json upgrade = actions[0]["edit"]["changes"][old];
    REQUIRE(upgrade.size() >= 1);
    CHECK(upgrade[0]["range"] == json{{"start", {{"line", 1}, {"character", 23}}}, {"end", {{"line", 1}, {"character", 24}}}});
    CHECK(upgrade[0]["newText"] == "9");
}

TEST_CASE("lsp server: every request with params of the wrong shape gets one answer, and the server goes on") {
    mxkit_test::TempTree tree;
    std::string uri = "file://" + (tree.root() / "a.mtlx").string();
    Session s;
    s.request(1, "initialize", {{"rootUri", "file://" + tree.root().string()}});
    s.send({{"method", "textDocument/didOpen"}, {"params", {{"textDocument", {{"uri", uri}, {"version", 1}, {"text", kMisnamed}}}}}});
    json position{{"line", 2}, {"character", 5}};
    std::vector<json> shapes = {nullptr, 5, "x", json::array(), json::object(), {{"textDocument", 5}},
                                {{"textDocument", {{"uri", 5}}}},
                                {{"textDocument", {{"uri", uri}}}, {"position", {{"line", "a"}, {"character", 0}}}},
                                {{"textDocument", {{"uri", uri}}}, {"position", {{"line", 4000000000LL}, {"character", 0}}}},
                                {{"textDocument", {{"uri", uri}}}, {"position", {{"line", 100000}, {"character", 100000}}}},
                                {{"textDocument", {{"uri", uri}}}, {"position", position}, {"range", 3}},
                                {{"textDocument", {{"uri", uri}}}, {"range", {{"start", position}, {"end", position}}}, {"context", 5}},
                                {{"textDocument", {{"uri", uri}, {"version", "v"}}}, {"contentChanges", 5}},
                                {{"textDocument", {{"uri", uri}, {"version", 2}}}, {"contentChanges", {{{"range", 1}, {"text", "x"}}}}},
                                {{"textDocument", {{"uri", "untitled:1"}, {"version", 1}, {"text", "<materialx"}}}}};
    int id = 100;
    for (const char* method : {"textDocument/hover", "textDocument/definition", "textDocument/codeAction", "textDocument/didOpen",
                               "textDocument/didChange", "textDocument/didSave", "textDocument/didClose"})
        for (const json& params : shapes) {
            CAPTURE(method);
            CAPTURE(params.dump());
            s.sent.clear();
            CHECK_NOTHROW(s.send({{"id", ++id}, {"method", method}, {"params", params}}));
            std::size_t answers = 0;
            for (const json& m : s.sent) answers += m.contains("id") && m["id"] == id ? 1 : 0;
            CHECK(answers == 1);
            CHECK_NOTHROW(s.send({{"method", method}, {"params", params}}));
        }
    CHECK_NOTHROW(s.server.lintSettled(Server::Clock::now() + std::chrono::seconds(1)));
    CHECK(s.request(++id, "shutdown")["result"].is_null());
}

TEST_CASE("lsp code actions: TextEdits replace just what differs, line by line, never inside a character") {
    json edits = textEdits("a\nname=\"ND_a\" x\nb\nnodedef=\"ND_a\"\n", "a\nname=\"ND_bc\" x\nb\nnodedef=\"ND_bc\"\n");
    REQUIRE(edits.size() == 2);
    CHECK(edits[0]["range"] == json{{"start", {{"line", 1}, {"character", 9}}}, {"end", {{"line", 1}, {"character", 10}}}});
    CHECK(edits[0]["newText"] == "bc");
    CHECK(edits[1]["range"] == json{{"start", {{"line", 3}, {"character", 12}}}, {"end", {{"line", 3}, {"character", 13}}}});
    // "ä" (C3 A4) to "ö" (C3 B6) share their first byte: the edit still spans the whole character.
    edits = textEdits("𝄞xä\n", "𝄞xö\n");
    REQUIRE(edits.size() == 1);
    CHECK(edits[0]["range"] == json{{"start", {{"line", 0}, {"character", 3}}}, {"end", {{"line", 0}, {"character", 4}}}});
    CHECK(edits[0]["newText"] == "ö");
    // Lines added: one edit over the middle.
    edits = textEdits("a\nb\n", "a\nx\ny\nb\n");
    REQUIRE(edits.size() == 1);
    CHECK(edits[0]["range"] == json{{"start", {{"line", 1}, {"character", 0}}}, {"end", {{"line", 1}, {"character", 0}}}});
    CHECK(edits[0]["newText"] == "x\ny\n");
    CHECK(textEdits("same", "same").empty());
}
