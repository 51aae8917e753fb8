#pragma once
// The language server's wire format: JSON-RPC 2.0 messages, each framed by a `Content-Length` header
// (the Language Server Protocol's base protocol). Reading is a push parser, fed whatever bytes arrived,
// so that a message split over reads, or several in one read, come out whole and in order; what cannot be
// a message (a header without a length, a body that is no JSON, a body over the limit) comes out as an
// error item in its place, and the bytes after it are read as the next message. docs/editors.md.

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace mxkit::lsp {

// JSON-RPC and LSP error codes.
enum class ErrorCode : int {
    ParseError = -32700,
    InvalidRequest = -32600,
    MethodNotFound = -32601,
    InvalidParams = -32602,
    InternalError = -32603,
    ServerNotInitialized = -32002,
    RequestFailed = -32803,
};

struct Incoming {
    enum class Kind {
        Message,       // `message` holds the JSON body
        BadFrame,      // the headers were unusable; `error` says how (the header block is dropped)
        BadBody,       // the body was no JSON (`error`): answered with a ParseError
        TooLarge,      // the body exceeded the limit (`error`); its bytes are skipped as they arrive
    };
    Kind kind = Kind::Message;
    nlohmann::json message;
    std::string error;
};

class MessageReader {
public:
    // Editors send whole documents in didOpen and didChange; 64 MiB is far past any .mtlx an editor holds.
    static constexpr std::size_t kDefaultMaxBody = std::size_t(64) << 20;
    // A header block is a line or two; one this long without its blank line is no header.
    static constexpr std::size_t kMaxHeader = 8192;

    explicit MessageReader(std::size_t maxBody = kDefaultMaxBody) : maxBody_(maxBody) {}
    void feed(std::string_view bytes);
    // The next complete item, or nothing until more bytes are fed.
    std::optional<Incoming> next();
    // Bytes fed but not yet part of an item (a message still arriving).
    std::size_t pending() const { return buffer_.size() - start_; }

private:
    std::optional<Incoming> parseHeaders(std::size_t end, std::size_t terminator);
    void compact();

    std::size_t maxBody_;
    std::string buffer_;
    std::size_t start_ = 0;                  // where unread bytes begin in buffer_
    std::optional<std::size_t> bodyLength_;  // set once the headers of the message in progress are read
    std::size_t skip_ = 0;                   // bytes of an oversized body still to drop
};

// A message framed for the wire: its Content-Length header, a blank line, its JSON (invalid UTF-8 in
// strings replaced, so that any text a document held can be sent).
std::string frame(const nlohmann::json& message);

// A JSON-RPC error response to request `id` (null when the request could not be read).
nlohmann::json errorResponse(const nlohmann::json& id, ErrorCode code, std::string message);

}  // namespace mxkit::lsp
