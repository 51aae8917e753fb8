// The language server's framing (lsp/transport.h): messages split over reads or packed into one, and what
// cannot be a message — no or a bad Content-Length, a body that is no JSON, a body over the limit — each
// reported in its place without losing the messages after it.

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "mxkit/lsp/transport.h"

using namespace mxkit::lsp;
using nlohmann::json;

namespace {

std::vector<Incoming> drain(MessageReader& reader) {
    std::vector<Incoming> items;
    while (std::optional<Incoming> item = reader.next()) items.push_back(std::move(*item));
    return items;
}

const std::string kPing = frame({{"jsonrpc", "2.0"}, {"id", 1}, {"method", "ping"}});

}  // namespace

TEST_CASE("lsp transport: a framed message reads back as it was written") {
    json message{{"jsonrpc", "2.0"}, {"id", 7}, {"method", "textDocument/hover"}, {"params", {{"text", "ä €𝄞"}}}};
    std::string bytes = frame(message);
    CHECK(bytes.rfind("Content-Length: ", 0) == 0);
    MessageReader reader;
    reader.feed(bytes);
    std::vector<Incoming> items = drain(reader);
    REQUIRE(items.size() == 1);
    CHECK(items[0].kind == Incoming::Kind::Message);
    CHECK(items[0].message == message);
    CHECK(reader.pending() == 0);
}

TEST_CASE("lsp transport: a message arriving a byte at a time comes out once, whole") {
    MessageReader reader;
    std::string bytes = kPing + kPing;
    std::vector<Incoming> items;
    for (char c : bytes) {
        reader.feed(std::string_view(&c, 1));
        for (Incoming& item : drain(reader)) items.push_back(std::move(item));
    }
    REQUIRE(items.size() == 2);
    CHECK(items[0].message["method"] == "ping");
    CHECK(items[1].message["method"] == "ping");
}

TEST_CASE("lsp transport: a header block split in the middle of its blank line") {
    MessageReader reader;
    std::size_t split = kPing.find("\r\n\r\n") + 2;
    reader.feed(kPing.substr(0, split));
    CHECK(drain(reader).empty());
    reader.feed(kPing.substr(split));
    CHECK(drain(reader).size() == 1);
}

TEST_CASE("lsp transport: headers are case-insensitive, Content-Type is ignored and bare newlines are taken") {
    MessageReader reader;
    std::string body = R"({"jsonrpc":"2.0","method":"exit"})";
    reader.feed("content-type: application/vscode-jsonrpc; charset=utf-8\r\ncontent-length: " + std::to_string(body.size()) + "\r\n\r\n" + body);
    reader.feed("Content-Length: " + std::to_string(body.size()) + "\n\n" + body);
    std::vector<Incoming> items = drain(reader);
    REQUIRE(items.size() == 2);
    CHECK(items[0].message["method"] == "exit");
    CHECK(items[1].message["method"] == "exit");
}

TEST_CASE("lsp transport: a bad or missing Content-Length is reported and the next message still reads") {
    for (std::string header : {"Content-Length: twelve", "Content-Length: -5", "Content-Length: 99999999999999999999999",
                               "Content-Length:", "X-Other: 1", "garbage without a colon"}) {
        CAPTURE(header);
        MessageReader reader;
        reader.feed(header + "\r\n\r\n" + kPing);
        std::vector<Incoming> items = drain(reader);
        REQUIRE(items.size() == 2);
        CHECK(items[0].kind == Incoming::Kind::BadFrame);
        CHECK(!items[0].error.empty());
        CHECK(items[1].kind == Incoming::Kind::Message);
        CHECK(items[1].message["method"] == "ping");
    }
    MessageReader reader;
    reader.feed("Content-Length: 12x\r\n\r\n");
    std::vector<Incoming> items = drain(reader);
    REQUIRE(items.size() == 1);
    CHECK(items[0].error.find("'12x' is not a byte count") != std::string::npos);
}

TEST_CASE("lsp transport: a body that is no JSON is a BadBody item, and framing goes on after it") {
    MessageReader reader;
    std::string garbage = "{this is not json";
    reader.feed("Content-Length: " + std::to_string(garbage.size()) + "\r\n\r\n" + garbage + kPing);
    std::vector<Incoming> items = drain(reader);
    REQUIRE(items.size() == 2);
    CHECK(items[0].kind == Incoming::Kind::BadBody);
    CHECK(items[1].message["method"] == "ping");
    // Invalid UTF-8 inside a JSON string is no JSON either.
    std::string invalid = "{\"a\":\"\xff\xfe\"}";
    reader.feed("Content-Length: " + std::to_string(invalid.size()) + "\r\n\r\n" + invalid);
    items = drain(reader);
    REQUIRE(items.size() == 1);
    CHECK(items[0].kind == Incoming::Kind::BadBody);
}

TEST_CASE("lsp transport: a body over the limit is skipped as it arrives, never held") {
    MessageReader reader(64);
    std::string big(1000, 'x');
    reader.feed("Content-Length: 1000\r\n\r\n" + big.substr(0, 10));
    std::vector<Incoming> items = drain(reader);
    REQUIRE(items.size() == 1);
    CHECK(items[0].kind == Incoming::Kind::TooLarge);
    CHECK(items[0].error.find("1000 bytes") != std::string::npos);
    // The rest of it, in pieces, then a message: only the message comes out, and nothing is kept.
    for (std::size_t at = 10; at < big.size(); at += 100) reader.feed(big.substr(at, 100));
    CHECK(reader.pending() == 0);
    CHECK(drain(reader).empty());
    reader.feed(kPing);
    items = drain(reader);
    REQUIRE(items.size() == 1);
    CHECK(items[0].message["method"] == "ping");
}

TEST_CASE("lsp transport: endless header bytes are dropped, not buffered without bound") {
    MessageReader reader;
    std::string junk(MessageReader::kMaxHeader + 10, 'z');
    reader.feed(junk);
    std::vector<Incoming> items = drain(reader);
    REQUIRE(items.size() == 1);
    CHECK(items[0].kind == Incoming::Kind::BadFrame);
    CHECK(reader.pending() == 0);
    reader.feed("\r\n" + kPing);
    items = drain(reader);
    // The stray line end before the headers is part of their block, which is no problem.
    REQUIRE(items.size() == 1);
    CHECK(items[0].message["method"] == "ping");
}

TEST_CASE("lsp transport: an error response carries the code and the request's id") {
    json response = errorResponse(5, ErrorCode::MethodNotFound, "no method 'x'");
    CHECK(response["jsonrpc"] == "2.0");
    CHECK(response["id"] == 5);
    CHECK(response["error"]["code"] == -32601);
    CHECK(errorResponse(nullptr, ErrorCode::ParseError, "bad")["id"].is_null());
    // Text that is no UTF-8 is still sent (replaced), never an exception.
    CHECK_NOTHROW(frame({{"message", std::string("\xff")}}));
}

TEST_CASE("lsp transport: random bytes and damaged messages never throw, and memory stays bounded") {
    std::uint32_t state = 12345;
    auto random = [&](std::uint32_t below) {
        state = state * 1664525u + 1013904223u;
        return (state >> 8) % below;
    };
    MessageReader reader(4096);
    std::size_t messages = 0;
    for (int round = 0; round < 3000; ++round) {
        std::string chunk;
        switch (random(4)) {
        case 0: chunk = kPing; break;
        case 1: {  // a message with a byte changed
            chunk = kPing;
            chunk[random(static_cast<std::uint32_t>(chunk.size()))] = static_cast<char>(random(256));
            break;
        }
        case 2:  // a header announcing more than the limit, or a little
            chunk = "Content-Length: " + std::to_string(random(2) ? random(100000) : random(20)) + "\r\n\r\n";
            break;
        default:
            for (std::uint32_t i = random(64); i > 0; --i) chunk += static_cast<char>(random(256));
        }
        CHECK_NOTHROW(reader.feed(chunk));
        std::optional<Incoming> item;
        do {
            CHECK_NOTHROW(item = reader.next());
            if (item && item->kind == Incoming::Kind::Message) ++messages;
        } while (item);
        // What is held is at most a header block and a body under the limit.
        REQUIRE(reader.pending() <= MessageReader::kMaxHeader + 4096 + kPing.size() + 64);
    }
    CHECK(messages > 0);
}
