#include "mxkit/lsp/transport.h"

#include <algorithm>
#include <cctype>

#include <fmt/core.h>

namespace mxkit::lsp {
namespace {

// Header names are case-insensitive (the protocol's headers are HTTP's).
bool isContentLength(std::string_view name) {
    constexpr std::string_view kName = "content-length";
    return name.size() == kName.size() && std::equal(name.begin(), name.end(), kName.begin(), [](char a, char b) {
               return std::tolower(static_cast<unsigned char>(a)) == b;
           });
}

std::string_view trimmed(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
    return text;
}

Incoming failure(Incoming::Kind kind, std::string error) {
    Incoming item;
    item.kind = kind;
    item.error = std::move(error);
    return item;
}

}  // namespace

void MessageReader::feed(std::string_view bytes) {
    // An oversized body is dropped as it comes, never held.
    std::size_t dropped = std::min(skip_, bytes.size());
    skip_ -= dropped;
    bytes.remove_prefix(dropped);
    buffer_.append(bytes);
}

void MessageReader::compact() {
    if (start_ > 0 && (start_ == buffer_.size() || start_ > (std::size_t(1) << 16))) {
        buffer_.erase(0, start_);
        start_ = 0;
    }
}

std::optional<Incoming> MessageReader::parseHeaders(std::size_t end, std::size_t terminator) {
    std::string_view block(buffer_.data() + start_, end - start_);
    start_ = end + terminator;
    std::optional<std::size_t> length;
    std::string problem;
    while (!block.empty()) {
        std::size_t newline = block.find('\n');
        std::string_view line = trimmed(block.substr(0, newline));
        block.remove_prefix(newline == std::string_view::npos ? block.size() : newline + 1);
        if (line.empty()) continue;
        std::size_t colon = line.find(':');
        if (colon == std::string_view::npos) {
            if (problem.empty()) problem = fmt::format("header line '{}' has no ':'", line.substr(0, 80));
            continue;
        }
        if (!isContentLength(trimmed(line.substr(0, colon)))) continue;  // Content-Type and the like
        std::string_view value = trimmed(line.substr(colon + 1));
        std::size_t n = 0;
        bool digits = !value.empty() && value.size() <= 18;
        for (char c : value) {
            if (c < '0' || c > '9') digits = false;
            else n = n * 10 + static_cast<std::size_t>(c - '0');
        }
        if (!digits) {
            problem = fmt::format("Content-Length '{}' is not a byte count", value.substr(0, 80));
            length.reset();
            break;
        }
        length = n;
    }
    if (!length) {
        if (problem.empty()) problem = "the message has no Content-Length header";
        return failure(Incoming::Kind::BadFrame, problem);
    }
    if (*length > maxBody_) {
        // Its bytes are dropped as they come, so that the message after it is read as one.
        std::size_t have = std::min(*length, buffer_.size() - start_);
        start_ += have;
        skip_ = *length - have;
        return failure(Incoming::Kind::TooLarge,
                       fmt::format("a message of {} bytes is over the limit of {} bytes; skipped", *length, maxBody_));
    }
    bodyLength_ = *length;
    return std::nullopt;
}

std::optional<Incoming> MessageReader::next() {
    for (;;) {
        if (!bodyLength_) {
            if (skip_ > 0) return std::nullopt;
            std::string_view rest(buffer_.data() + start_, buffer_.size() - start_);
            // The headers end at a blank line; "\n\n" is taken as well as the protocol's "\r\n\r\n".
            std::size_t crlf = rest.find("\r\n\r\n"), lf = rest.find("\n\n");
            std::size_t end = std::min(crlf, lf);
            if (end == std::string_view::npos) {
                if (rest.size() <= kMaxHeader) return std::nullopt;
                // No header is this long: drop what came, and read on from the next line.
                std::size_t newline = rest.rfind('\n');
                start_ += newline == std::string_view::npos ? rest.size() : newline + 1;
                compact();
                return failure(Incoming::Kind::BadFrame,
                               fmt::format("{} bytes without the blank line that ends a message's headers; dropped",
                                           kMaxHeader));
            }
            std::optional<Incoming> bad = parseHeaders(start_ + end, end == crlf ? 4 : 2);
            compact();
            if (bad) return bad;
            continue;
        }
        if (buffer_.size() - start_ < *bodyLength_) return std::nullopt;
        std::string_view body(buffer_.data() + start_, *bodyLength_);
        start_ += *bodyLength_;
        bodyLength_.reset();
        Incoming item;
        item.message = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
        compact();
        if (item.message.is_discarded()) return failure(Incoming::Kind::BadBody, "the message body is not JSON");
        return item;
    }
}

std::string frame(const nlohmann::json& message) {
    std::string body = message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return fmt::format("Content-Length: {}\r\n\r\n", body.size()) + body;
}

nlohmann::json errorResponse(const nlohmann::json& id, ErrorCode code, std::string message) {
    return {{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", static_cast<int>(code)}, {"message", std::move(message)}}}};
}

}  // namespace mxkit::lsp
