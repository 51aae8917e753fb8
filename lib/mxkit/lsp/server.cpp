#include "mxkit/lsp/server.h"

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <csignal>
#include <deque>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/core.h>
#include <unistd.h>

#include "mxkit/lint/config.h"
#include "mxkit/lsp/code_actions.h"
#include "mxkit/lsp/definition.h"
#include "mxkit/lsp/diagnostics.h"
#include "mxkit/lsp/document_view.h"
#include "mxkit/lsp/hover.h"
#include "mxkit/lsp/locations.h"
#include "mxkit/resolve/canonical_path.h"
#include "mxkit/version.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace mxkit::lsp {

struct Server::OpenDocument {
    std::string uri;
    fs::path path;  // the file it is linted as
    long long version = 0;
    std::unique_ptr<TextDocument> text;
    std::vector<lint::Finding> findings;       // of the text last linted
    std::optional<Clock::time_point> due;      // changed since, and to be linted then
    // The text read for hover and definition, kept until the text or the linter (whose library set it
    // points into) changes: an editor asks on every pointer rest.
    SearchPath searchPath;  // the view's
    std::unique_ptr<DocumentView> view;
};

namespace {

// A request's params that are not what the method takes: answered with InvalidParams.
struct BadParams {
    std::string message;
};
struct UnknownMethod {};

const json& member(const json& object, const char* key) {
    if (!object.is_object() || !object.contains(key)) throw BadParams{fmt::format("'{}' is missing", key)};
    return object[key];
}

std::string stringMember(const json& object, const char* key) {
    const json& value = member(object, key);
    if (!value.is_string()) throw BadParams{fmt::format("'{}' is not a string", key)};
    return value.get<std::string>();
}

std::uint32_t countMember(const json& object, const char* key) {
    const json& value = member(object, key);
    if (!value.is_number_integer() || value.get<long long>() < 0 || value.get<long long>() > 0x7fffffff)
        throw BadParams{fmt::format("'{}' is not a position", key)};
    return value.get<std::uint32_t>();
}

Position positionOf(const json& position) { return {countMember(position, "line"), countMember(position, "character")}; }

Range rangeOfJson(const json& range) { return {positionOf(member(range, "start")), positionOf(member(range, "end"))}; }

std::optional<std::string> readFile(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::optional<fs::file_time_type> modified(const fs::path& file) {
    std::error_code ec;
    fs::file_time_type time = fs::last_write_time(file, ec);
    if (ec) return std::nullopt;
    return time;
}

}  // namespace

Server::Server(ServerOptions options, std::function<void(const json&)> send)
    : options_(std::move(options)), send_(std::move(send)) {}

Server::~Server() = default;

void Server::receive(const Incoming& incoming) {
    switch (incoming.kind) {
    case Incoming::Kind::Message: handle(incoming.message); return;
    case Incoming::Kind::BadBody: send_(errorResponse(nullptr, ErrorCode::ParseError, incoming.error)); return;
    case Incoming::Kind::TooLarge: send_(errorResponse(nullptr, ErrorCode::InvalidRequest, incoming.error)); return;
    case Incoming::Kind::BadFrame:
        // No message to answer: the client's log (our stderr) is where this can be seen.
        fmt::print(stderr, "mxlint --lsp: {}\n", incoming.error);
        return;
    }
}

void Server::handle(const json& message) {
    json id = message.is_object() && message.contains("id") ? message["id"] : json();
    if (!id.is_null() && !id.is_string() && !id.is_number_integer()) id = nullptr;
    if (!message.is_object() || message.value("jsonrpc", json()) != "2.0") {
        send_(errorResponse(id, ErrorCode::InvalidRequest, "not a JSON-RPC 2.0 message"));
        return;
    }
    if (!message.contains("method")) return;  // a response to a request of ours: none are made
    if (!message["method"].is_string()) {
        send_(errorResponse(id, ErrorCode::InvalidRequest, "the method is not a string"));
        return;
    }
    std::string method = message["method"].get<std::string>();
    json params = message.contains("params") ? message["params"] : json::object();
    bool isRequest = message.contains("id");
    try {
        if (!isRequest) {
            notification(method, params);
            return;
        }
        if (!initialized_ && method != "initialize") {
            send_(errorResponse(id, ErrorCode::ServerNotInitialized, "the server is not initialized yet"));
            return;
        }
        if (shutDown_) {
            send_(errorResponse(id, ErrorCode::InvalidRequest, "the server is shut down"));
            return;
        }
        json result = request(method, params);
        send_({{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}});
    } catch (const BadParams& bad) {
        if (isRequest) send_(errorResponse(id, ErrorCode::InvalidParams, fmt::format("{}: {}", method, bad.message)));
        else fmt::print(stderr, "mxlint --lsp: {}: {}\n", method, bad.message);
    } catch (const UnknownMethod&) {
        send_(errorResponse(id, ErrorCode::MethodNotFound, fmt::format("no method '{}'", method)));
    } catch (const json::exception& e) {
        if (isRequest) send_(errorResponse(id, ErrorCode::InvalidParams, fmt::format("{}: {}", method, e.what())));
        else fmt::print(stderr, "mxlint --lsp: {}: {}\n", method, e.what());
    } catch (const std::exception& e) {
        if (isRequest) send_(errorResponse(id, ErrorCode::InternalError, fmt::format("{}: {}", method, e.what())));
        else fmt::print(stderr, "mxlint --lsp: {}: {}\n", method, e.what());
    }
}

json Server::request(const std::string& method, const json& params) {
    if (method == "initialize") {
        if (initialized_) throw BadParams{"the server is initialized already"};
        return initialize(params);
    }
    if (method == "shutdown") {
        shutDown_ = true;
        return nullptr;
    }
    if (method == "textDocument/codeAction") return codeAction(params);
    if (method == "textDocument/hover") return hover(params);
    if (method == "textDocument/definition") return definition(params);
    throw UnknownMethod{};
}

void Server::notification(const std::string& method, const json& params) {
    if (method == "exit") {
        exited_ = true;
        return;
    }
    // Before initialize, and after shutdown, every other notification is dropped.
    if (!initialized_ || shutDown_) return;
    if (method == "textDocument/didOpen") {
        open(params);
    } else if (method == "textDocument/didChange") {
        change(params);
    } else if (method == "textDocument/didSave") {
        if (OpenDocument* document = documentOf(params)) {
            // A saved file may be a library file other documents are checked against: read everything afresh.
            dropLinter();
            lint(*document);
        }
    } else if (method == "textDocument/didClose") {
        std::string uri = stringMember(member(params, "textDocument"), "uri");
        if (documents_.erase(uri)) publish(uri, std::nullopt, json::array());
    }
    // Other notifications ($/cancelRequest, initialized, workspace/...) need nothing.
}

json Server::initialize(const json& params) {
    initialized_ = true;
    // The project root, as mxlint finds it from the working folder, found from the workspace folder.
    fs::path folder;
    if (params.is_object()) {
        if (params.contains("workspaceFolders") && params["workspaceFolders"].is_array() && !params["workspaceFolders"].empty() &&
            params["workspaceFolders"][0].is_object() && params["workspaceFolders"][0].value("uri", json()).is_string())
            folder = pathOfUri(params["workspaceFolders"][0]["uri"].get<std::string>()).value_or(fs::path());
        else if (params.value("rootUri", json()).is_string())
            folder = pathOfUri(params["rootUri"].get<std::string>()).value_or(fs::path());
    }
    root_ = lint::findProjectRoot(options_.lint.configFile, options_.lint.useConfig, folder);
    return {{"capabilities",
             {{"positionEncoding", "utf-16"},
              {"textDocumentSync", {{"openClose", true}, {"change", 1}, {"save", {{"includeText", false}}}}},
              {"codeActionProvider", {{"codeActionKinds", json::array({"quickfix"})}}},
              {"hoverProvider", true},
              {"definitionProvider", true}}},
            {"serverInfo", {{"name", "mxlint"}, {"version", MXKIT_VERSION}}}};
}

Server::OpenDocument* Server::documentOf(const json& params) {
    std::string uri = stringMember(member(params, "textDocument"), "uri");
    auto found = documents_.find(uri);
    return found == documents_.end() ? nullptr : found->second.get();
}

void Server::open(const json& params) {
    const json& item = member(params, "textDocument");
    auto document = std::make_unique<OpenDocument>();
    document->uri = stringMember(item, "uri");
    // A document that is no file yet (an editor's untitled buffer) is linted as a file in the project root.
    document->path = pathOfUri(document->uri).value_or(root_->folder / "untitled.mtlx");
    document->version = item.value("version", 0LL);
    document->text = std::make_unique<TextDocument>(stringMember(item, "text"));
    std::string uri = document->uri;
    documents_[uri] = std::move(document);
    lint(*documents_[uri]);
}

void Server::change(const json& params) {
    OpenDocument* document = documentOf(params);
    if (!document) throw BadParams{"the document is not open"};
    const json& changes = member(params, "contentChanges");
    if (!changes.is_array()) throw BadParams{"'contentChanges' is not an array"};
    std::string text = document->text->text;
    for (const json& c : changes) {
        std::string replacement = stringMember(c, "text");
        if (c.contains("range")) {
            // An incremental change, from a client that sends them although the server asked for full text.
            TextLines lines(text);
            Range range = rangeOfJson(c["range"]);
            std::size_t from = lines.offsetOf(range.start), to = std::max(from, lines.offsetOf(range.end));
            text.replace(from, to - from, replacement);
        } else {
            text = std::move(replacement);
        }
    }
    document->view.reset();
    document->text = std::make_unique<TextDocument>(std::move(text));
    document->version = member(params, "textDocument").value("version", document->version + 1);
    document->due = Clock::now() + options_.debounce;
}

std::optional<Server::Clock::time_point> Server::lintSettled(Clock::time_point now) {
    std::optional<Clock::time_point> next;
    for (auto& [uri, document] : documents_) {
        if (!document->due) continue;
        if (*document->due <= now) lint(*document);
        else if (!next || *document->due < *next) next = document->due;
    }
    return next;
}

void Server::dropLinter() {
    for (auto& [uri, document] : documents_) document->view.reset();
    linter_.reset();
}

lint::Linter& Server::linterFor(const fs::path& file) {
    if (options_.lint.useConfig) {
        std::optional<fs::path> config = options_.lint.configFile ? options_.lint.configFile : lint::findConfig(file);
        if (config) {
            std::optional<fs::file_time_type> time = modified(*config);
            auto known = configTimes_.find(*config);
            if (known != configTimes_.end() && time && known->second != *time) dropLinter();
            if (time) configTimes_[*config] = *time;
        }
    }
    if (!linter_) linter_ = std::make_unique<lint::Linter>(options_.lint);
    return *linter_;
}

std::optional<std::string> Server::textOf(const fs::path& file) const {
    fs::path canonical = canonicalPath(file);
    for (const auto& [uri, document] : documents_)
        if (canonicalPath(document->path) == canonical) return document->text->text;
    return readFile(file);
}

void Server::lint(OpenDocument& document) {
    document.due.reset();
    document.findings.clear();
    lint::Linter& linter = linterFor(document.path);
    // A file mxlint would not lint (an `exclude` of its configuration or of --exclude) gets no diagnostics.
    std::error_code ec;
    if (fs::exists(document.path, ec)) {
        lint::CollectOptions collect;
        collect.exclude = options_.exclude;
        collect.root = root_->folder;
        if (options_.lint.useConfig) collect.configFor = [&linter](const fs::path& p) { return linter.configFor(p); };
        lint::Collected collected = lint::collectFiles({document.path.string()}, collect);
        if (!collected.error && collected.files.empty()) {
            publish(document.uri, document.version, json::array());
            return;
        }
    }
    lint::FileLint result = linter.lintText(document.path, document.text->text);
    json diagnostics = json::array();
    if (result.fatal) {
        // Nothing could be linted (a bad .mxlint.json): that is the one thing to show.
        const Diagnostic& d = *result.fatal;
        diagnostics.push_back({{"range", toJson(Range{})}, {"severity", 1}, {"code", d.code}, {"source", "mxlint"},
                               {"message", d.location.str().empty() ? d.message : d.location.str() + ": " + d.message}});
    } else {
        document.findings = std::move(result.findings);
        TextSource texts = [this](const fs::path& p) { return textOf(p); };
        for (const lint::Finding& f : document.findings)
            diagnostics.push_back(diagnosticOf(f, document.path.string(), document.text->lines, texts));
    }
    publish(document.uri, document.version, std::move(diagnostics));
}

void Server::publish(const std::string& uri, std::optional<long long> version, json diagnostics) {
    json params{{"uri", uri}, {"diagnostics", std::move(diagnostics)}};
    if (version) params["version"] = *version;
    send_({{"jsonrpc", "2.0"}, {"method", "textDocument/publishDiagnostics"}, {"params", std::move(params)}});
}

json Server::codeAction(const json& params) {
    OpenDocument* document = documentOf(params);
    Range range = rangeOfJson(member(params, "range"));
    if (!document) return json::array();
    if (document->due) lint(*document);  // the fixes are those of the text as it is now
    const TextLines& lines = document->text->lines;
    json context = params.value("context", json::object());
    json diagnostics = context.is_object() ? context.value("diagnostics", json::array()) : json::array();
    if (!diagnostics.is_array()) diagnostics = json::array();
    FixScope scope;
    for (const auto& [uri, open] : documents_) scope.openTexts[canonicalPath(open->path)] = open->text->text;
    // As mxlint --fix: a rename of a definition in the project reaches every document under the project
    // root, found as `mxlint ROOT` finds them.
    lint::ProjectPaths paths(root_->folder);
    bool renamesInProject = std::any_of(document->findings.begin(), document->findings.end(), [&](const lint::Finding& f) {
        return !f.renameTo.empty() && touches(f, lines, range) && paths(f.diagnostic.location.path())[0] != '/';
    });
    if (renamesInProject) {
        lint::CollectOptions collect;
        collect.exclude = options_.exclude;
        collect.root = root_->folder;
        lint::Linter& linter = linterFor(document->path);
        if (options_.lint.useConfig) collect.configFor = [&linter](const fs::path& p) { return linter.configFor(p); };
        lint::Collected project = lint::collectFiles({root_->folder.string()}, collect);
        scope.documents = project.files;
        scope.unseen = project.unseen;
    }
    return codeActions(document->findings, lines, range, scope, diagnostics);
}

const DocumentView* Server::viewOf(OpenDocument& document) {
    lint::Linter& linter = linterFor(document.path);  // first: it may be made anew, dropping the views
    if (!document.view) {
        lint::Linter::FileSetting setting = linter.settingFor(document.path);
        if (!setting.libraries) return nullptr;
        // The search path is the view's to keep; the library set stays the linter's.
        document.searchPath = std::move(setting.searchPath);
        document.view = std::make_unique<DocumentView>(document.text->text, document.path.string(), *setting.libraries,
                                                       document.searchPath);
    }
    return document.view.get();
}

json Server::hover(const json& params) {
    Position position = positionOf(member(params, "position"));
    OpenDocument* document = documentOf(params);
    const DocumentView* view = document ? viewOf(*document) : nullptr;
    if (!view) return nullptr;
    std::optional<json> found = lsp::hover(*view, document->text->lines, position);
    return found ? *found : json();
}

json Server::definition(const json& params) {
    Position position = positionOf(member(params, "position"));
    OpenDocument* document = documentOf(params);
    const DocumentView* view = document ? viewOf(*document) : nullptr;
    if (!view) return json::array();
    TextSource texts = [this](const fs::path& p) { return textOf(p); };
    return lsp::definition(*view, document->text->lines, position, texts);
}

// ---- stdio ---------------------------------------------------------------------------------------------

namespace {

// What the reading thread hands the server: items in order, then the end of the input.
class Inbox {
public:
    void push(Incoming item) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            items_.push_back(std::move(item));
        }
        ready_.notify_one();
    }
    void close() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            closed_ = true;
        }
        ready_.notify_one();
    }
    // The next item; nothing when `until` came first or the input ended (`ended` then says so).
    std::optional<Incoming> pop(std::optional<Server::Clock::time_point> until, bool& ended) {
        std::unique_lock<std::mutex> lock(mutex_);
        auto ready = [&] { return !items_.empty() || closed_; };
        if (until) ready_.wait_until(lock, *until, ready);
        else ready_.wait(lock, ready);
        if (items_.empty()) {
            ended = closed_;
            return std::nullopt;
        }
        Incoming item = std::move(items_.front());
        items_.pop_front();
        return item;
    }

private:
    std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<Incoming> items_;
    bool closed_ = false;
};

bool writeAll(int fd, const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}

}  // namespace

int runLanguageServer(const ServerOptions& options, int input, int output) {
    // A client that goes away makes writes fail, which ends the server; it must not kill it with SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    auto inbox = std::make_shared<Inbox>();
    // Reading blocks, and the debounce needs the server awake while it does: a thread reads. It is left
    // running at the end (blocked in read, holding only the inbox), since nothing can wake it portably.
    std::thread([inbox, input] {
        MessageReader reader;
        std::vector<char> buffer(std::size_t(1) << 16);
        for (;;) {
            ssize_t n = ::read(input, buffer.data(), buffer.size());
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) break;
            reader.feed(std::string_view(buffer.data(), static_cast<std::size_t>(n)));
            while (std::optional<Incoming> item = reader.next()) inbox->push(std::move(*item));
        }
        if (reader.pending() > 0) fmt::print(stderr, "mxlint --lsp: the input ended inside a message\n");
        inbox->close();
    }).detach();

    bool writeFailed = false;
    Server server(options, [&](const json& message) {
        if (!writeFailed && !writeAll(output, frame(message))) writeFailed = true;
    });
    for (;;) {
        std::optional<Server::Clock::time_point> due = server.lintSettled(Server::Clock::now());
        bool ended = false;
        std::optional<Incoming> item = inbox->pop(due, ended);
        if (ended) {
            fmt::print(stderr, "mxlint --lsp: the client closed the connection{}\n", server.shutDown() ? "" : " without shutdown");
            return server.exitCode();
        }
        if (item) server.receive(*item);
        if (server.exited()) return server.exitCode();
        if (writeFailed) {
            fmt::print(stderr, "mxlint --lsp: cannot write to the client; stopping\n");
            return 1;
        }
    }
}

}  // namespace mxkit::lsp
