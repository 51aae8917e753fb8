#pragma once
// mxlint --lsp: a Language Server over stdio. Documents are linted as mxlint lints them (the same rules,
// .mxlint.json and project root), from the editor's text rather than the file on disk, and their findings
// published as diagnostics with ranges; quick fixes for fixable findings, hover with a nodedef's signature,
// go to definition. docs/editors.md.

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mxkit/lint/linter.h"
#include "mxkit/lint/project.h"
#include "mxkit/lsp/positions.h"
#include "mxkit/lsp/transport.h"

namespace mxkit::lsp {

struct ServerOptions {
    lint::LintOptions lint;              // as mxlint's flags set them (--select, --library, --config, ...)
    std::vector<std::string> exclude;    // --exclude
    // A document is linted once no change to it has come for this long (and at once when opened or saved).
    std::chrono::milliseconds debounce{200};
};

class DocumentView;

// Serves the protocol on `input` and `output` (file descriptors) until the client sends exit, or closes
// its end. Returns the process's exit code: 0 after shutdown then exit, 1 otherwise (the protocol's rule).
int runLanguageServer(const ServerOptions& options, int input = 0, int output = 1);

// The protocol itself, apart from the I/O: each message from the client in, the messages to it out
// through `send`; lintSettled drives the debounce.
class Server {
public:
    using Clock = std::chrono::steady_clock;
    Server(ServerOptions options, std::function<void(const nlohmann::json&)> send);
    ~Server();
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    void receive(const Incoming& incoming);
    // Lints the documents whose last change is `debounce` old at `now`; returns when the next one will be.
    std::optional<Clock::time_point> lintSettled(Clock::time_point now);
    bool exited() const { return exited_; }
    bool shutDown() const { return shutDown_; }
    int exitCode() const { return shutDown_ ? 0 : 1; }

private:
    struct OpenDocument;
    void handle(const nlohmann::json& message);
    nlohmann::json request(const std::string& method, const nlohmann::json& params);
    void notification(const std::string& method, const nlohmann::json& params);
    nlohmann::json initialize(const nlohmann::json& params);
    void open(const nlohmann::json& params);
    void change(const nlohmann::json& params);
    OpenDocument* documentOf(const nlohmann::json& params);
    void lint(OpenDocument& document);
    void publish(const std::string& uri, std::optional<long long> version, nlohmann::json diagnostics);
    lint::Linter& linterFor(const std::filesystem::path& file);
    void dropLinter();
    const DocumentView* viewOf(OpenDocument& document);
    std::optional<std::string> textOf(const std::filesystem::path& file) const;
    nlohmann::json codeAction(const nlohmann::json& params);
    nlohmann::json hover(const nlohmann::json& params);
    nlohmann::json definition(const nlohmann::json& params);

    ServerOptions options_;
    std::function<void(const nlohmann::json&)> send_;
    std::unique_ptr<lint::Linter> linter_;
    // The modification time of each configuration file the linter has read: one that changes on disk
    // makes a new linter (the linter keeps what it read).
    std::map<std::filesystem::path, std::filesystem::file_time_type> configTimes_;
    std::optional<lint::ProjectRoot> root_;
    std::map<std::string, std::unique_ptr<OpenDocument>> documents_;  // by URI
    bool initialized_ = false, shutDown_ = false, exited_ = false;
};

}  // namespace mxkit::lsp
