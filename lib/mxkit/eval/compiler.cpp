#include "mxkit/eval/compiler.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <deque>
#include <exception>
#include <map>
#include <pthread.h>
#include <set>
#include <unordered_map>

#include "mxkit/eval/colorspace.h"
#include "mxkit/eval/texture.h"
#include "mxkit/model/colorspaces.h"
#include "mxkit/model/value.h"
#include "mxkit/model/wording.h"
#include "mxkit/semantics/file_reference.h"
#include "mxkit/semantics/inheritance.h"
#include "mxkit/semantics/connections.h"

namespace mxkit::eval {

int registerComponents(std::string_view type) {
    if (type == "float" || type == "integer" || type == "boolean") return 1;
    if (type == "vector2") return 2;
    if (type == "color3" || type == "vector3") return 3;
    if (type == "color4" || type == "vector4") return 4;
    if (type == "matrix33") return 9;
    if (type == "matrix44") return 16;
    if (type == "string" || type == "filename" || type == "geomname") return 0;
    return -1;
}

namespace {

// The compiler recurses once per node upstream (compileNode -> bindInput -> connection -> compileNode),
// a few KiB of stack per level, and far more under AddressSanitizer, whose redzones make these frames
// ~100 KiB. So that the same graphs compile (and maxGraphDepth is the limit a user meets) whatever
// thread calls compile(), the compiler runs on a thread of its own with a stack sized for the limit; the
// memory is reserved, not touched, until a deep graph needs it. A check of the stack in use backs it up
// (kStackReserve short of the end), so that even a graph that outgrows it is an error, not a crash.
#if defined(__SANITIZE_ADDRESS__)
#define MXKIT_BIG_FRAMES 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MXKIT_BIG_FRAMES 1
#endif
#endif
#ifdef MXKIT_BIG_FRAMES
constexpr std::size_t kCompilerStack = std::size_t{1} << 30;
constexpr std::size_t kStackReserve = std::size_t{32} << 20;
#else
constexpr std::size_t kCompilerStack = std::size_t{64} << 20;
constexpr std::size_t kStackReserve = std::size_t{2} << 20;
#endif

// Runs `work` on a new thread with a stack of `stackBytes`, and waits for it; an exception it throws is
// thrown here. False (and `work` not run) when no such thread can be made.
template <class Work>
bool runOnOwnStack(std::size_t stackBytes, Work& work) {
    struct Call {
        Work* work;
        std::exception_ptr failure;
        static void* run(void* self) {
            Call* call = static_cast<Call*>(self);
            try {
                (*call->work)();
            } catch (...) {
                call->failure = std::current_exception();
            }
            return nullptr;
        }
    } call{&work, nullptr};
    pthread_attr_t attributes;
    if (pthread_attr_init(&attributes) != 0) return false;
    pthread_t thread;
    bool started = pthread_attr_setstacksize(&attributes, stackBytes) == 0 &&
                   pthread_create(&thread, &attributes, &Call::run, &call) == 0;
    pthread_attr_destroy(&attributes);
    if (!started) return false;
    pthread_join(thread, nullptr);
    if (call.failure) std::rethrow_exception(call.failure);
    return true;
}

// What an input is bound to: a register, or text for string and filename inputs.
struct Binding {
    int reg = -1;
    std::string text;
    std::string type;
    std::string colorspace;  // of a filename value: the colour space its image is in
    SourceLocation location;  // of a filename value: where it was written, for messages about its file
};

// One instance of a graph being compiled: the document root, a compound nodegraph, or a functional
// nodegraph expanded for one node instance.
struct Scope {
    int id = 0;
    const Element* container = nullptr;  // whose children are the nodes of this scope
    ElementPath path;                    // root..container, for fileprefix and tokens
    const Scope* parent = nullptr;       // where a compound graph's input connections point
    bool functional = false;
    // A functional graph's interface: the nodedef's inputs, bound on first use to the instance's inputs
    // (compiled in the instance's scope) or to the nodedef's defaults. Binding lazily compiles only the
    // inputs the graph reads, and lets a shifted copy of the scope bind them again, shifted.
    const Element* nodedef = nullptr;
    const Element* instance = nullptr;        // null when the graph is evaluated on its own
    const Scope* instanceScope = nullptr;
    mutable std::map<std::string, Binding> interface;
    std::map<std::string, std::string> tokens;        // interface token values for filenames
    // 0: the geometry as given; 1, 2: one texel further in u, in v (for nodes that differentiate).
    int geometryVariant = 0;
    std::string_view ns;                              // the namespace in force at its nodes
    std::string prefix;                               // name path prefix for messages
    std::string documentFile;                         // file the container was read from
};

struct NodeResult {
    std::vector<std::string> names;  // nodedef output names, in order
    std::vector<int> regs;           // -1 for a string or filename output, whose text is in `texts`
    std::vector<Binding> texts;      // as many as `names` when an output is text, else none
    void add(const Binding& b) {
        regs.push_back(b.reg);
        if (b.reg < 0 || !texts.empty()) {
            texts.resize(regs.size());
            texts.back() = b;
        }
    }
};

// Adds the components of a value to `out` in register order: numbers as they are, a struct's members one
// after the other.
void appendComponents(const Value& value, std::vector<float>& out) {
    out.insert(out.end(), value.floats.begin(), value.floats.end());
    for (int i : value.integers) out.push_back(static_cast<float>(i));
    for (const Value& member : value.members) appendComponents(member, out);
}

// A float, vector, colour or matrix value as MaterialX's reader takes it when a component is no number:
// fromValueString<float> reads each component with a stream, which stops at the first character that cannot
// continue the number and checks nothing after it ("0.5.0" is 0.5). Null when a component has no leading
// number at all, or when the value is of another type.
std::optional<std::string> asMaterialXReads(std::string_view type, std::string_view text) {
    const bool floats = type == "float" || type.rfind("vector", 0) == 0 || type.rfind("color", 0) == 0 ||
                        type.rfind("matrix", 0) == 0;
    if (!floats) return std::nullopt;
    std::string read;
    for (std::size_t from = 0; from <= text.size();) {
        std::size_t comma = text.find(',', from);
        std::string_view token = text.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from);
        while (!token.empty() && (token.front() == ' ' || token.front() == '\t')) token.remove_prefix(1);
        float value = 0.0f;
        auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value, std::chars_format::general);
        if (ec != std::errc() || end == token.data()) return std::nullopt;
        read += (read.empty() ? "" : ", ") + std::string(token.substr(0, static_cast<std::size_t>(end - token.data())));
        if (comma == std::string_view::npos) break;
        from = comma + 1;
    }
    return read;
}

// An inline implementation whose sourcecode reads a member of an input ("{{in}}.st_0.ss"), or passes the
// input on ("{{in}}"): what it computes is the same for every target, so the CPU evaluates it too.
struct MemberAccess {
    std::string input;
    std::vector<std::string> members;
};
std::optional<MemberAccess> memberAccessOf(std::string_view code) {
    auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!code.empty() && isSpace(code.front())) code.remove_prefix(1);
    while (!code.empty() && isSpace(code.back())) code.remove_suffix(1);
    if (code.substr(0, 2) != "{{") return std::nullopt;
    std::size_t close = code.find("}}");
    if (close == std::string_view::npos || close == 2) return std::nullopt;
    MemberAccess access{std::string(code.substr(2, close - 2)), {}};
    auto isWord = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    if (!std::all_of(access.input.begin(), access.input.end(), isWord)) return std::nullopt;
    for (std::string_view rest = code.substr(close + 2); !rest.empty();) {
        if (rest.front() != '.') return std::nullopt;
        rest.remove_prefix(1);
        std::size_t n = 0;
        while (n < rest.size() && isWord(rest[n])) ++n;
        if (n == 0) return std::nullopt;
        access.members.emplace_back(rest.substr(0, n));
        rest.remove_prefix(n);
    }
    return access;
}

class Compiler {
public:
    Compiler(const Document& doc, const DefinitionLookup& defs, const CompileOptions& options)
        : doc_(doc), defs_(defs), options_(options), types_(defs.types()) {}
    // Floats per value of `type`: registerComponents's for the built-in types; a struct (a <typedef> with
    // members) holds its members' one after the other, in typedef order. -1 when it is not data.
    int components(std::string_view type, int depth = 0) const {
        int n = registerComponents(type);
        if (n >= 0 || !types_ || depth > 32) return n;  // (a typedef that contains itself is no data)
        const TypeDef* def = types_->find(type);
        if (!def || def->members.empty()) return -1;
        int total = 0;
        for (const TypeMember& m : def->members) {
            int k = components(m.type, depth + 1);
            if (k <= 0) return -1;
            total += k;
        }
        return total;
    }
    // What an input of `type` holds when neither it nor its nodedef gives a value: zero, and for a struct
    // its typedef's member defaults (zero where a member has none).
    std::vector<float> defaultValue(std::string_view type, int depth = 0) const {
        const TypeDef* def = types_ && registerComponents(type) < 0 ? types_->find(type) : nullptr;
        std::vector<float> value;
        if (!def || depth > 32) return value;
        for (const TypeMember& m : def->members) {
            std::vector<float> member;
            if (!m.value.empty())
                if (ValueResult parsed = parseValue(m.type, m.value, types_)) appendComponents(*parsed.value, member);
            if (member.empty()) member = defaultValue(m.type, depth + 1);
            member.resize(static_cast<std::size_t>(std::max(0, components(m.type))), 0.0f);
            value.insert(value.end(), member.begin(), member.end());
        }
        return value;
    }
    // A nodedef's inputs, tokens and outputs with the inherited ones (DefinitionLookup::portsOf), asked
    // once per nodedef.
    const NodeDefPorts& portsOf(const Element& nodedef) {
        auto [it, made] = nodedefPorts_.try_emplace(&nodedef);
        if (made) it->second = defs_.portsOf(nodedef);
        return it->second;
    }
    const std::vector<const Element*>& inputsOf(const Element& nodedef) { return portsOf(nodedef).inputs; }
    // The names and types of a nodedef's outputs, inherited ones included.
    std::vector<std::string> outputNames(const Element& nodedef, std::vector<std::string>& types);
    const Element* inputOf(const Element& nodedef, std::string_view name) {
        for (const Element* input : inputsOf(nodedef))
            if (input->name() == name) return input;
        return nullptr;
    }
    // The member `access` reads of a nodedef's input, as a register of `type`: a constant's components, or a
    // view of the input's register (a struct's members lie one after the other in it).
    template <typename InstanceInput>
    std::optional<Binding> readMember(const MemberAccess& access, const Element& nodedef, InstanceInput instanceInput,
                                      const std::string& type, const std::string& path, const Element& node,
                                      const Scope& scope, std::size_t depth);
    // The lowest stack address compileNode may reach (0: not known, no check).
    void limitStack(std::uintptr_t lowest) { stackLimit_ = lowest; }

    CompileResult run(std::string_view elementPath, std::string_view output);

private:
    Scope& newScope() {
        scopes_.emplace_back();
        scopes_.back().id = static_cast<int>(scopes_.size());
        return scopes_.back();
    }
    // The same scope with the geometry shifted one texel (variant 1: in u, 2: in v); its enclosing scopes
    // are shifted too, so that everything upstream reads the shifted geometry.
    const Scope* shifted(const Scope* scope, int variant) {
        if (!scope || scope->geometryVariant == variant) return scope;
        auto key = std::make_pair(scope->id, variant);
        if (auto it = shiftedScopes_.find(key); it != shiftedScopes_.end()) return it->second;
        const Scope* parent = shifted(scope->parent, variant);
        const Scope* instanceScope = shifted(scope->instanceScope, variant);
        Scope& s = newScope();
        int id = s.id;
        s = *scope;
        s.id = id;
        s.parent = parent;
        s.instanceScope = instanceScope;
        s.interface.clear();
        s.geometryVariant = variant;
        shiftedScopes_[key] = &s;
        return &s;
    }
    // The scope of the compound nodegraph `graph` inside `around` (the document's scope for a top-level
    // graph, the scope of the graph holding it for a nested one, as MaterialX resolves a nested graph's
    // interfacename in its parent's interface): one per graph and place, so that each of its nodes compiles
    // once however many ports read it. Its own inputs connect out into `around`.
    const Scope& compoundScope(const Element& graph, const Scope& around) {
        auto [it, made] = graphScopes_.try_emplace(std::make_pair(around.id, &graph));
        if (made) {
            Scope& g = newScope();
            g.container = &graph;
            g.path = around.path;
            g.path.push_back(&graph);
            g.parent = &around;
            g.tokens = around.tokens;
            g.geometryVariant = around.geometryVariant;
            g.prefix = around.prefix + std::string(graph.name()) + "/";
            g.documentFile = graph.location.path();
            std::string_view ns = graph.attribute("namespace");
            g.ns = ns.empty() ? around.ns : ns;
            it->second = &g;
        }
        return *it->second;
    }
    void error(const std::string& message, const SourceLocation& where, const char* code = "eval/compile") {
        result_.diagnostics.push_back(Diagnostic{Severity::Error, code, message, where, {}});
    }
    int newRegister(const std::string& type) {
        RegisterInfo r;
        r.components = components(type);
        r.offset = program_.registerFileFloats;
        r.type = type;
        program_.registerFileFloats += static_cast<std::size_t>(r.components) * kBatchSize;
        program_.registers.push_back(r);
        return static_cast<int>(program_.registers.size()) - 1;
    }
    int constantRegister(const std::string& type, const std::vector<float>& value) {
        int reg = newRegister(type);
        RegisterInfo& r = program_.registers[static_cast<std::size_t>(reg)];
        r.constant = true;
        r.constantOffset = program_.constants.size();
        program_.constants.insert(program_.constants.end(), value.begin(), value.end());
        program_.constants.resize(r.constantOffset + static_cast<std::size_t>(r.components), 0.0f);
        return reg;
    }
    // The binding of a register, typed as the register is.
    Binding registerBinding(int reg) const {
        Binding b;
        b.reg = reg;
        b.type = program_.registers[static_cast<std::size_t>(reg)].type;
        return b;
    }
    Binding outputBinding(const NodeResult& node, std::size_t i) const {
        return node.regs[i] < 0 ? node.texts[i] : registerBinding(node.regs[i]);
    }
    bool isConstant(int reg) const { return reg < 0 || program_.registers[static_cast<std::size_t>(reg)].constant; }

    std::optional<Binding> valueBinding(const std::string& type, const Element& holder, const ElementPath& path,
                                        const Scope& scope);
    // The file a filename value names, located (semantics/file_reference.h), with the colour space in force;
    // empty, with a warning at the value, when no file is found: never a name left for the working folder.
    std::string locatedFile(const Element& holder, const ElementPath& path, const Scope& scope, std::string& colorspace);
    // A colour value tagged with (or inheriting) a colour space other than the document's is converted to
    // the document's, as MaterialX's shader generators do for color3 and color4 values.
    void toWorkingSpace(std::vector<float>& value, int components, const Element& holder, const ElementPath& path);
    // `owner` is the node holding `port` (null for graph outputs and graph inputs): it is part of the
    // element path that fileprefix, tokens and colorspace inherit through.
    std::optional<Binding> connection(const Element& port, const Scope& scope, const std::string& type,
                                      std::size_t depth, bool& present, const Element* owner = nullptr);
    std::optional<Binding> pickOutput(const NodeResult& node, const Element& nodeElement, const Element& port,
                                      const std::string& prefix);
    std::optional<NodeResult> compileNode(const Element& node, const Scope& scope, std::size_t depth);
    std::optional<Binding> bindInput(const Element& ndInput, const Element* instance, const Scope& scope,
                                     const Element& node, std::size_t depth);
    std::optional<Binding> geometricDefault(const std::string& geomprop, const std::string& type,
                                            const SourceLocation& where, const Scope& scope, std::size_t depth);
    std::optional<NodeResult> expandGraph(const Element& graph, const Element& nodedef, const Element* instance,
                                          const Scope& instanceScope, std::size_t depth);
    std::optional<Binding> compileGraphOutput(const Element& out, const Scope& scope, std::size_t depth);
    bool emit(Instruction ins, const std::vector<std::string>& outputTypes, std::vector<int>& outRegs);

    const Document& doc_;
    const DefinitionLookup& defs_;
    const CompileOptions& options_;
    CompileResult result_;
    Program program_;
    std::deque<Scope> scopes_;
    std::deque<Element> synthetic_;  // geometric nodes made for defaultgeomprop, kept alive
    std::map<std::string, const Element*> geometricNodes_;
    std::map<std::pair<int, const Element*>, NodeResult> memo_;
    std::set<std::pair<int, const Element*>> inProgress_;
    std::set<std::pair<int, const Element*>> portsInProgress_;  // connection()'s ports, for cycles of ports
    std::map<std::pair<int, int>, const Scope*> shiftedScopes_;
    std::uintptr_t stackLimit_ = 0;
    std::unordered_map<const Element*, NodeDefPorts> nodedefPorts_;
    std::map<std::pair<int, const Element*>, const Scope*> graphScopes_;  // compoundScope's, by (around, graph)
    GraphNodes nodes_;
    const TypeTable* types_ = nullptr;
};

template <typename InstanceInput>
std::optional<Binding> Compiler::readMember(const MemberAccess& access, const Element& nodedef, InstanceInput instanceInput,
                                            const std::string& type, const std::string& path, const Element& node,
                                            const Scope& scope, std::size_t depth) {
    const Element* ndInput = inputOf(nodedef, access.input);
    if (!ndInput) {
        error("the sourcecode of nodedef '" + std::string(nodedef.name()) + "' reads '" + access.input + "', which is not one of its inputs",
              node.location, "eval/no-implementation");
        return std::nullopt;
    }
    std::optional<Binding> in = bindInput(*ndInput, instanceInput(ndInput), scope, node, depth);
    if (!in) return std::nullopt;
    std::string memberType = in->type;
    int offset = 0;
    static const std::vector<TypeMember> noMembers;
    for (const std::string& name : access.members) {
        const TypeDef* def = types_ ? types_->find(memberType) : nullptr;
        const TypeMember* found = nullptr;
        for (const TypeMember& m : def ? def->members : noMembers) {
            if (m.name == name) {
                found = &m;
                break;
            }
            offset += components(m.type);
        }
        if (!found) {
            error("'" + path + "' reads member '" + name + "' of " + withArticle(memberType) + ", which has none of that name",
                  node.location, "eval/type");
            return std::nullopt;
        }
        memberType = found->type;
    }
    const int width = components(memberType);
    if (in->reg < 0 || width <= 0 || width != components(type)) {
        error("'" + path + "' reads " + withArticle(memberType) + " for its " + type + " output", node.location, "eval/type");
        return std::nullopt;
    }
    const RegisterInfo base = program_.registers[static_cast<std::size_t>(in->reg)];
    if (base.constant) {
        auto first = program_.constants.begin() + static_cast<std::ptrdiff_t>(base.constantOffset + static_cast<std::size_t>(offset));
        return registerBinding(constantRegister(type, std::vector<float>(first, first + width)));
    }
    RegisterInfo view = base;
    view.components = width;
    view.offset = base.offset + static_cast<std::size_t>(offset) * kBatchSize;
    view.type = type;
    program_.registers.push_back(view);
    return registerBinding(static_cast<int>(program_.registers.size()) - 1);
}

std::vector<std::string> Compiler::outputNames(const Element& nodedef, std::vector<std::string>& types) {
    std::vector<std::string> names;
    for (const Element* o : portsOf(nodedef).outputs) {
        names.emplace_back(o->name());
        types.emplace_back(o->type());
    }
    if (names.empty() && !nodedef.type().empty()) {  // pre-1.38 style: the type on the nodedef itself
        names.emplace_back("out");
        types.emplace_back(nodedef.type());
    }
    return names;
}

std::optional<Binding> Compiler::valueBinding(const std::string& type, const Element& holder, const ElementPath& path,
                                              const Scope& scope) {
    std::string_view text = holder.attribute("value");
    int comps = components(type);
    if (comps == 0) {
        Binding b;
        b.type = type;
        if (type == "filename" && !text.empty()) {
            b.text = locatedFile(holder, path, scope, b.colorspace);
            b.location = holder.location;
        } else {
            b.text = std::string(text);
        }
        return b;
    }
    if (comps < 0) {
        error("cannot evaluate a value of type '" + type + "': mxkit evaluates data types only", holder.location);
        return std::nullopt;
    }
    ValueResult parsed = parseValue(type, text, types_);
    if (!parsed)
        if (std::optional<std::string> read = asMaterialXReads(type, text)) {
            // mxlint reports the defect (spec/invalid-value); the value means what it means to MaterialX.
            if (ValueResult lenient = parseValue(type, *read, types_)) {
                result_.diagnostics.push_back(Diagnostic{
                    Severity::Warning, "eval/value",
                    "bad " + type + " value '" + std::string(text) + "': read as '" + *read +
                        "', as MaterialX's reader takes each component's leading number",
                    holder.location, {}});
                parsed = std::move(lenient);
            }
        }
    if (!parsed) {
        error("bad " + type + " value '" + std::string(text) + "': " + (parsed.error ? parsed.error->message : ""),
              holder.location, "eval/value");
        return std::nullopt;
    }
    std::vector<float> floats;
    appendComponents(*parsed.value, floats);
    if (isColorManagedType(type)) toWorkingSpace(floats, comps, holder, path);
    Binding b;
    b.type = type;
    b.reg = constantRegister(type, floats);
    return b;
}

std::string Compiler::locatedFile(const Element& holder, const ElementPath& path, const Scope& scope,
                                  std::string& colorspace) {
    const SearchPath none;
    FileReference ref = resolveFileReference(path, options_.searchPath ? *options_.searchPath : none, scope.tokens,
                                             scope.documentFile);
    colorspace = ref.colorspace;
    auto missing = [&](std::string problem) { result_.diagnostics.push_back(missingTexture(std::move(problem), holder.location)); };
    switch (ref.kind) {
        case FileReference::Kind::Empty: return {};
        case FileReference::Kind::Uri:
            missing("'" + ref.resolved + "' is not a local file");
            return {};
        case FileReference::Kind::Open:
            missing("file '" + ref.resolved + "' has tokens with no value (" +
                    (ref.unresolved.empty() ? std::string("host or geometry tokens") : ref.unresolved.front()) + ")");
            return {};
        case FileReference::Kind::File:
        case FileReference::Kind::Tiles: break;
    }
    if (ref.found()) return ref.located.string();
    std::string folder = std::filesystem::path(ref.documentFile).parent_path().string();
    missing(std::string(ref.kind == FileReference::Kind::Tiles ? "no tile (1001 to 1100) of image '" : "image '") +
            ref.resolved + "' " + (ref.kind == FileReference::Kind::Tiles ? "exists" : "is not found") + " (looked beside '" +
            (folder.empty() ? std::string(".") : folder) + "', then on the search path)");
    return {};
}

void Compiler::toWorkingSpace(std::vector<float>& value, int components, const Element& holder, const ElementPath& path) {
    std::string_view source = activeColorSpace(path);
    std::string_view working = workingColorSpace(doc_.root);
    if (isUnmanagedColorSpace(source) || isUnmanagedColorSpace(working) || source == working) return;
    ColorTransformResult transform = colorTransform(source, working);
    if (!transform) {
        result_.diagnostics.push_back(Diagnostic{Severity::Warning, "eval/colorspace",
                                                 "the colour value is not converted to '" + std::string(working) +
                                                     "': " + transform.error,
                                                 holder.location, {}});
        return;
    }
    if (transform.transform->isIdentity || static_cast<int>(value.size()) < components) return;
    applyColorTransform(*transform.transform, value.data(), value.data(), components, 1, 1);
}

std::optional<Binding> Compiler::pickOutput(const NodeResult& node, const Element& nodeElement, const Element& port,
                                            const std::string& prefix) {
    std::string_view wanted = port.attribute("output");
    if (wanted.empty()) {
        if (node.regs.size() == 1) return outputBinding(node, 0);
        error("'" + std::string(port.name()) + "' connects to multi-output node '" + prefix + std::string(nodeElement.name()) +
                  "' without saying which output",
              port.location);
        return std::nullopt;
    }
    for (std::size_t i = 0; i < node.names.size(); ++i)
        if (node.names[i] == wanted)
            return outputBinding(node, i);
    error("node '" + prefix + std::string(nodeElement.name()) + "' has no output '" + std::string(wanted) + "'", port.location);
    return std::nullopt;
}

std::optional<Binding> Compiler::connection(const Element& port, const Scope& scope, const std::string& type,
                                            std::size_t depth, bool& present, const Element* owner) {
    present = true;
    // Ports can name each other without a node between them (an interface input naming a graph output that
    // reads that input, an output naming itself): compileNode's cycle check never sees those.
    auto key = std::make_pair(scope.id, &port);
    if (portsInProgress_.count(key)) {
        error("'" + std::string(port.name()) + "' is part of a cycle: its connection leads back to itself", port.location,
              "eval/cycle");
        return std::nullopt;
    }
    if (depth > options_.maxGraphDepth) {
        error("the graph is deeper than " + std::to_string(options_.maxGraphDepth) + " connections (mxkit's limit)",
              port.location, "eval/too-deep");
        return std::nullopt;
    }
    portsInProgress_.insert(key);
    struct Done {
        std::set<std::pair<int, const Element*>>& set;
        std::pair<int, const Element*> key;
        ~Done() { set.erase(key); }
    } done{portsInProgress_, key};
    auto checkType = [&](std::optional<Binding> b) -> std::optional<Binding> {
        if (b && !type.empty() && b->type != type) {
            error("'" + std::string(port.name()) + "' is " + type + " but is connected to " + withArticle(b->type) + " output",
                  port.location, "eval/type");
            return std::nullopt;
        }
        return b;
    };
    auto scopeName = [&] {
        return scope.prefix.empty() ? std::string("the document") : "'" + scope.prefix.substr(0, scope.prefix.size() - 1) + "'";
    };
    Connection c = connectionOf(port, *scope.container, doc_.root, nodes_);
    switch (c.kind) {
        case Connection::Kind::Missing: {
            std::string name(c.name), what = c.attribute;
            if (what == "nodename")
                error("'" + std::string(port.name()) + "' connects to '" + name + "', which is not a node in " + scopeName(),
                      port.location, "eval/connection");
            else if (what == "nodegraph")
                error("'" + std::string(port.name()) + "' connects to nodegraph '" + name + "', which does not exist",
                      port.location, "eval/connection");
            else if (c.nodeGraph)
                error("nodegraph '" + std::string(c.nodeGraph->name()) + "' has no output" + (name.empty() ? "" : " '" + name + "'"),
                      port.location, "eval/connection");
            else
                error("'" + std::string(port.name()) + "' connects to output '" + name + "', which is not an output of the document",
                      port.location, "eval/connection");
            return std::nullopt;
        }
        case Connection::Kind::Node: {
            std::optional<NodeResult> r = compileNode(*c.node, scope, depth + 1);
            if (!r) return std::nullopt;
            return checkType(pickOutput(*r, *c.node, port, scope.prefix));
        }
        case Connection::Kind::GraphOutput: {
            // A nodegraph nested in the port's graph is compiled inside that graph, where its own inputs
            // connect; a top-level one inside the document, shifted as the reading scope is.
            const bool nested = scope.container != &doc_.root &&
                                nodes_.nodeGraph(*scope.container, c.nodeGraph->name()) == c.nodeGraph;
            const Scope& graph = nested ? compoundScope(*c.nodeGraph, scope)
                                        : *shifted(&compoundScope(*c.nodeGraph, scopes_.front()), scope.geometryVariant);
            return checkType(compileGraphOutput(*c.output, graph, depth + 1));
        }
        case Connection::Kind::DocumentOutput:
            return checkType(compileGraphOutput(*c.output, scopes_.front(), depth + 1));
        case Connection::Kind::Interface: break;
        case Connection::Kind::None:
            if (!port.hasAttribute("value")) {
                present = false;
                return std::nullopt;
            }
            ElementPath path = scope.path;
            if (owner) path.push_back(owner);
            path.push_back(&port);
            return checkType(valueBinding(type.empty() ? std::string(port.type()) : type, port, path, scope));
    }

    std::string_view iface = c.interfaceName;
    if (scope.functional) {
        std::string key(iface);
        if (auto it = scope.interface.find(key); it != scope.interface.end()) return checkType(it->second);
        const Element* ndInput = inputOf(*scope.nodedef, iface);
        if (!ndInput) {
            error("interfacename '" + key + "' names no input of nodedef '" + std::string(scope.nodedef->name()) + "'",
                  port.location, "eval/connection");
            return std::nullopt;
        }
        const Element* instanceInput = nullptr;
        if (scope.instance)
            for (const Element* in : scope.instance->childElements("input"))
                if (in->name() == iface) instanceInput = in;
        const Element& instance = scope.instance ? *scope.instance : *scope.container;
        std::optional<Binding> b = bindInput(*ndInput, instanceInput, *scope.instanceScope, instance, depth + 1);
        if (!b) return std::nullopt;
        scope.interface[key] = *b;
        return checkType(b);
    }
    const Element* graphInput = nodes_.interfaceInput(*scope.container, iface);
    if (!graphInput) {
        error("interfacename '" + std::string(iface) + "' names no input of " + scopeName(), port.location, "eval/connection");
        return std::nullopt;
    }
    // A compound graph's input connects outward; else it holds a value, read in the graph's own scope
    // (where the graph's fileprefix and tokens apply), or a defaultgeomprop; else it leaves the input that
    // reads it to its own default.
    const Scope& outer = scope.parent ? *scope.parent : scope;
    const Element* compound = &outer == &scope ? nullptr : scope.container;
    Connection outward = connectionOf(*graphInput, *outer.container, doc_.root, nodes_, nullptr, compound);
    if (compound && outward.kind == Connection::Kind::Node && nodes_.find(*outer.container, outward.node->name()) != outward.node) {
        // A nodename that names no node around the graph names one of the graph's own, in its own scope.
        std::optional<NodeResult> r = compileNode(*outward.node, scope, depth + 1);
        if (!r) return std::nullopt;
        return checkType(pickOutput(*r, *outward.node, *graphInput, scope.prefix));
    }
    if (outward.kind != Connection::Kind::None) {
        bool inner = false;
        std::optional<Binding> b = connection(*graphInput, outer, type, depth + 1, inner);
        if (inner || !b) return b;
        return checkType(b);
    }
    std::string inputType = type.empty() ? std::string(graphInput->type()) : type;
    PortDefault d = defaultOf(*graphInput);
    switch (d.kind) {
        case PortDefault::Kind::Value: {
            ElementPath path = scope.path;
            path.push_back(graphInput);
            return checkType(valueBinding(inputType, *graphInput, path, scope));
        }
        case PortDefault::Kind::GeomProp:
            return checkType(geometricDefault(std::string(d.text), inputType, graphInput->location, scope, depth));
        case PortDefault::Kind::Nothing: break;
    }
    present = false;
    return std::nullopt;
}

std::optional<Binding> Compiler::geometricDefault(const std::string& geomprop, const std::string& type,
                                                  const SourceLocation& where, const Scope& scope, std::size_t depth) {
    auto known = geometricNodes_.find(geomprop);
    const Element* node = known == geometricNodes_.end() ? nullptr : known->second;
    if (!node) {
        GeometricProperty property = geometricProperty(geomprop, defs_.findGeomPropDef(geomprop));
        if (property.category.empty()) {
            error("unknown defaultgeomprop '" + geomprop + "'", where, "eval/geomprop");
            return std::nullopt;
        }
        Element e = makeGeometricNode(property, type, "geomprop_" + geomprop);
        e.location = where;
        synthetic_.push_back(std::move(e));
        node = &synthetic_.back();
        geometricNodes_[geomprop] = node;
    }
    std::optional<NodeResult> r = compileNode(*node, *shifted(&scopes_.front(), scope.geometryVariant), depth + 1);
    if (!r || r->regs.size() != 1) return std::nullopt;
    return registerBinding(r->regs[0]);
}

std::optional<Binding> Compiler::bindInput(const Element& ndInput, const Element* instance, const Scope& scope,
                                           const Element& node, std::size_t depth) {
    std::string type(ndInput.type());
    if (instance) {
        bool present = false;
        std::optional<Binding> b = connection(*instance, scope, type, depth, present, &node);
        if (present) return b;
    }
    PortDefault d = defaultOf(ndInput);
    if (d.kind == PortDefault::Kind::Value) {
        ElementPath path{&ndInput};
        return valueBinding(type, ndInput, path, scope);
    }
    if (d.kind == PortDefault::Kind::GeomProp) return geometricDefault(std::string(d.text), type, node.location, scope, depth);
    int comps = components(type);
    if (comps == 0) {
        Binding text;
        text.type = type;
        return text;
    }
    if (comps < 0) {
        error("input '" + std::string(ndInput.name()) + "' has type '" + type + "', which cannot be evaluated", node.location);
        return std::nullopt;
    }
    return registerBinding(constantRegister(type, defaultValue(type)));
}

bool Compiler::emit(Instruction ins, const std::vector<std::string>& outputTypes, std::vector<int>& outRegs) {
    bool foldable = options_.foldConstants && !ins.kernel->readsGeometry;
    for (int reg : ins.inputs) foldable = foldable && isConstant(reg);
    if (foldable) {
        // Run the kernel once now, on one lane, and keep its results as constants.
        std::vector<std::vector<float>> inData(ins.inputs.size());
        std::vector<InPort> inPorts(ins.inputs.size());
        for (std::size_t i = 0; i < ins.inputs.size(); ++i) {
            if (ins.inputs[i] < 0) {
                inPorts[i].text = &ins.texts[i];
                continue;
            }
            const RegisterInfo& r = program_.registers[static_cast<std::size_t>(ins.inputs[i])];
            inData[i].assign(static_cast<std::size_t>(r.components) * kBatchSize, 0.0f);
            for (int c = 0; c < r.components; ++c)
                inData[i][static_cast<std::size_t>(c) * kBatchSize] = program_.constants[r.constantOffset + static_cast<std::size_t>(c)];
            inPorts[i].data = inData[i].data();
            inPorts[i].components = r.components;
        }
        std::vector<std::vector<float>> outData(outputTypes.size());
        std::vector<OutPort> outPorts(outputTypes.size());
        for (std::size_t o = 0; o < outputTypes.size(); ++o) {
            int comps = components(outputTypes[o]);
            outData[o].assign(static_cast<std::size_t>(comps) * kBatchSize, 0.0f);
            outPorts[o] = {outData[o].data(), comps};
        }
        GeometryBatch none;
        KernelCall call;
        call.count = 1;
        call.inputs = inPorts.data();
        call.inputCount = static_cast<int>(inPorts.size());
        call.outputs = outPorts.data();
        call.outputCount = static_cast<int>(outPorts.size());
        call.state = ins.state.get();
        call.geometry = &none;
        ins.kernel->run(call);
        for (std::size_t o = 0; o < outputTypes.size(); ++o) {
            std::vector<float> v;
            for (int c = 0; c < outPorts[o].components; ++c) v.push_back(outData[o][static_cast<std::size_t>(c) * kBatchSize]);
            outRegs.push_back(constantRegister(outputTypes[o], v));
        }
        return true;
    }
    if (program_.instructions.size() >= options_.maxInstructions) {
        error("the graph compiles to more than " + std::to_string(options_.maxInstructions) + " kernel calls (mxkit's limit)",
              ins.location, "eval/too-large");
        return false;
    }
    for (const std::string& t : outputTypes) outRegs.push_back(newRegister(t));
    ins.outputs = outRegs;
    program_.instructions.push_back(std::move(ins));
    return true;
}

std::optional<NodeResult> Compiler::compileNode(const Element& node, const Scope& scope, std::size_t depth) {
    auto key = std::make_pair(scope.id, &node);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    std::string path = scope.prefix + std::string(node.name());
    if (inProgress_.count(key)) {
        error("node '" + path + "' is part of a cycle: its value depends on itself", node.location, "eval/cycle");
        return std::nullopt;
    }
    if (depth > options_.maxGraphDepth) {
        error("the graph is deeper than " + std::to_string(options_.maxGraphDepth) + " nodes (mxkit's limit)", node.location,
              "eval/too-deep");
        return std::nullopt;
    }
    char marker = 0;
    if (stackLimit_ != 0 && reinterpret_cast<std::uintptr_t>(&marker) < stackLimit_) {
        error("the graph is too deep to compile: " + std::to_string(depth) +
                  " nodes upstream of one another fill the compiler's stack", node.location, "eval/too-deep");
        return std::nullopt;
    }
    inProgress_.insert(key);
    struct Done {
        std::set<std::pair<int, const Element*>>& set;
        std::pair<int, const Element*> key;
        ~Done() { set.erase(key); }
    } done{inProgress_, key};

    std::string why;
    std::string_view ns = node.attribute("namespace");
    if (ns.empty()) ns = scope.ns;
    const Element* nodedef = defs_.nodedefIn(node, ns, why);
    if (!nodedef) {
        error("no nodedef for <" + node.category + "> '" + path + "'" + (why.empty() ? "" : ": " + why), node.location,
              "eval/no-nodedef");
        return std::nullopt;
    }
    std::vector<std::string> outTypes;
    std::vector<std::string> outNames = outputNames(*nodedef, outTypes);
    for (std::size_t i = 0; i < outTypes.size(); ++i) {
        if (components(outTypes[i]) < 0) {
            error("'" + path + "' outputs " + outTypes[i] + ", which mxkit does not evaluate (closures and shaders are not data)",
                  node.location, "eval/not-data");
            return std::nullopt;
        }
    }
    std::optional<Implementation> impl = defs_.implementationFor(*nodedef, options_.target);
    // Without one for the target, an inline implementation for another that reads a member of an input.
    std::optional<MemberAccess> access;
    if (!impl && outTypes.size() == 1)
        if (std::optional<Implementation> any = defs_.implementationFor(*nodedef, {}); any && any->element)
            access = memberAccessOf(any->element->attribute("sourcecode"));
    if (!impl && !access) {
        error("nodedef '" + std::string(nodedef->name()) + "' of '" + path + "' has no implementation for target '" +
                  options_.target + "'",
              node.location, "eval/no-implementation");
        return std::nullopt;
    }

    for (const Element* c : node.childElements("input")) {
        if (!inputOf(*nodedef, c->name()))
            result_.diagnostics.push_back(Diagnostic{Severity::Warning, "eval/unknown-input",
                "input '" + std::string(c->name()) + "' of '" + path + "' is not on nodedef '" + std::string(nodedef->name()) +
                    "'; it is ignored",
                c->location, {}});
    }
    auto instanceInput = [&](const Element* ndInput) -> const Element* {
        for (const Element* c : node.childElements("input"))
            if (c->name() == ndInput->name()) return c;
        return nullptr;
    };

    NodeResult result;
    result.names = outNames;
    if (access) {
        std::optional<Binding> member = readMember(*access, *nodedef, instanceInput, outTypes[0], path, node, scope, depth);
        if (!member) return std::nullopt;
        result.add(*member);
    } else if (impl->nodegraph) {
        // The graph binds the interface inputs it reads, when it reads them.
        std::optional<NodeResult> expanded = expandGraph(*impl->nodegraph, *nodedef, &node, scope, depth);
        if (!expanded) return std::nullopt;
        result.regs = std::move(expanded->regs);
        result.texts = std::move(expanded->texts);
    } else {
        const KernelDefinition* kernel = findKernel(impl->function);
        if (!kernel) {
            error("no CPU kernel '" + impl->function + "' for nodedef '" + std::string(nodedef->name()) + "' (node '" + path + "')",
                  impl->element ? impl->element->location : node.location, "eval/no-kernel");
            return std::nullopt;
        }
        std::vector<const Element*> ndInputs = inputsOf(*nodedef);
        if (impl->declaredFor && impl->declaredFor != nodedef) {
            // Kernels read their ports by position: another nodedef of the same name must have the same ones.
            auto ports = [&](const Element& nd) {
                std::vector<std::string> out;
                for (const Element* input : inputsOf(nd)) out.push_back(std::string(input->name()) + " " + std::string(input->attribute("type")));
                std::vector<std::string> types;
                std::vector<std::string> names = outputNames(nd, types);
                for (std::size_t i = 0; i < names.size(); ++i) out.push_back("-> " + names[i] + " " + types[i]);
                return out;
            };
            std::vector<std::string> used = ports(*nodedef), declared = ports(*impl->declaredFor);
            if (used != declared) {
                auto list = [](const std::vector<std::string>& v) {
                    std::string s;
                    for (const std::string& p : v) s += (s.empty() ? "" : ", ") + p;
                    return s;
                };
                error("nodedef '" + std::string(nodedef->name()) + "' of '" + path + "' has the ports (" + list(used) +
                          ") but its CPU kernel '" + impl->function + "' takes those of the library's nodedef of that name at " +
                          impl->declaredFor->location.str() + " (" + list(declared) +
                          "); give the document's nodedef an implementation of its own, or the library's ports",
                      nodedef->location, "eval/kernel-interface");
                return std::nullopt;
            }
        }
        bool text = false;
        for (const std::string& t : outTypes) text = text || components(t) == 0;
        if (text) {
            // A string or filename is known when the graph is compiled or not at all: a node that passes
            // one input on gives that input's text (located, with its colour space, for a filename).
            const int passed = kernel->passedInput;
            if (passed < 0 || passed >= static_cast<int>(ndInputs.size()) || outTypes.size() != 1) {
                error("'" + path + "' outputs " + outTypes[0] + ", which mxkit evaluates only where a node passes one on (dot, constant)",
                      node.location, "eval/not-data");
                return std::nullopt;
            }
            const Element* ndInput = ndInputs[static_cast<std::size_t>(passed)];
            std::optional<Binding> b = bindInput(*ndInput, instanceInput(ndInput), scope, node, depth);
            if (!b) return std::nullopt;
            if (b->reg >= 0) {
                error("'" + path + "' outputs " + outTypes[0] + " but passes on " + withArticle(b->type), node.location, "eval/type");
                return std::nullopt;
            }
            b->type = outTypes[0];
            result.add(*b);
            memo_[key] = result;
            return result;
        }
        // Bind every input of the nodedef, in its order.
        std::vector<Binding> bindings;
        for (const Element* ndInput : ndInputs) {
            std::optional<Binding> b = bindInput(*ndInput, instanceInput(ndInput), scope, node, depth);
            if (!b) return std::nullopt;
            bindings.push_back(*b);
        }
        // A kernel that differentiates an input gets it again one texel further in u and in v: the upstream
        // graph is compiled a second and third time in shifted scopes (after the ports of the nodedef);
        // then at the unshifted point, which is the input itself except in a scope that is shifted already
        // (a texture lookup upstream of heighttonormal), where the differences must still be taken from it.
        if (int k = kernel->differentiatedInput; k >= 0 && k < static_cast<int>(ndInputs.size())) {
            for (int variant : {1, 2, 0}) {
                const Element* ndInput = ndInputs[static_cast<std::size_t>(k)];
                std::optional<Binding> b = bindInput(*ndInput, instanceInput(ndInput), *shifted(&scope, variant), node, depth);
                if (!b) return std::nullopt;
                bindings.push_back(*b);
                ndInputs.push_back(ndInput);
            }
        }
        Instruction ins;
        ins.kernel = kernel;
        ins.geometryVariant = kernel->readsGeometry ? scope.geometryVariant : 0;
        ins.node = path;
        ins.location = node.location;
        PrepareContext prep;
        prep.location = node.location;
        prep.diagnostics = &result_.diagnostics;
        prep.outputTypes = outTypes;
        prep.workingColorspace = std::string(workingColorSpace(doc_.root));
        for (std::size_t i = 0; i < bindings.size(); ++i) {
            const Binding& b = bindings[i];
            ins.inputs.push_back(b.reg);
            ins.texts.push_back(b.reg < 0 ? b.text : std::string());
            PrepareContext::Input pi;
            pi.name = std::string(ndInputs[i]->name());
            pi.type = b.type;
            pi.constant = isConstant(b.reg);
            pi.text = b.text;
            pi.colorspace = b.colorspace;
            pi.location = b.location;
            if (b.reg >= 0 && pi.constant) {
                const RegisterInfo& r = program_.registers[static_cast<std::size_t>(b.reg)];
                pi.value.assign(program_.constants.begin() + static_cast<std::ptrdiff_t>(r.constantOffset),
                                program_.constants.begin() + static_cast<std::ptrdiff_t>(r.constantOffset) + r.components);
            }
            prep.inputs.push_back(std::move(pi));
        }
        if (kernel->prepare) {
            std::size_t errorsBefore = result_.diagnostics.size();
            ins.state = kernel->prepare(prep);
            for (std::size_t i = errorsBefore; i < result_.diagnostics.size(); ++i)
                if (result_.diagnostics[i].severity == Severity::Error) return std::nullopt;
        }
        if (!emit(std::move(ins), outTypes, result.regs)) return std::nullopt;
    }
    memo_[key] = result;
    return result;
}

std::optional<Binding> Compiler::compileGraphOutput(const Element& out, const Scope& scope, std::size_t depth) {
    bool present = false;
    std::optional<Binding> b = connection(out, scope, std::string(out.type()), depth, present);
    if (present) return b;
    error("output '" + scope.prefix + std::string(out.name()) + "' is connected to nothing", out.location, "eval/connection");
    return std::nullopt;
}

std::optional<NodeResult> Compiler::expandGraph(const Element& graph, const Element& nodedef, const Element* instance,
                                                const Scope& instanceScope, std::size_t depth) {
    Scope& s = newScope();
    s.container = &graph;
    s.path = {&graph};
    s.parent = &instanceScope;
    s.functional = true;
    s.nodedef = &nodedef;
    s.instance = instance;
    s.instanceScope = &instanceScope;
    s.geometryVariant = instanceScope.geometryVariant;
    s.prefix = instanceScope.prefix + (instance ? std::string(instance->name()) : std::string(graph.name())) + "/";
    s.documentFile = graph.location.path();
    s.ns = defs_.namespaceOf(graph);
    // Interface tokens: the nodedef's defaults, overridden by the instance's own <token> values.
    for (const Element* t : portsOf(nodedef).tokens) s.tokens[std::string(t->name())] = std::string(t->attribute("value"));
    if (instance)
        for (const Element* t : instance->childElements("token")) s.tokens[std::string(t->name())] = std::string(t->attribute("value"));

    NodeResult r;
    std::vector<std::string> types;
    r.names = outputNames(nodedef, types);
    for (const std::string& name : r.names) {
        const Element* out = graph.findChild(name);
        if (!out || !out->is("output")) {
            error("nodegraph '" + std::string(graph.name()) + "' has no output '" + name + "' for nodedef '" +
                      std::string(nodedef.name()) + "'",
                  graph.location, "eval/connection");
            return std::nullopt;
        }
        std::optional<Binding> b = compileGraphOutput(*out, s, depth + 1);
        if (!b) return std::nullopt;
        r.add(*b);
    }
    return r;
}

CompileResult Compiler::run(std::string_view elementPath, std::string_view output) {
    Scope& root = newScope();
    root.container = &doc_.root;
    root.path = {&doc_.root};
    root.documentFile = doc_.path();
    root.ns = doc_.root.attribute("namespace");

    // The path's names, from the top level down: nodegraphs (nested ones too), then the element.
    std::vector<std::string> names;
    for (std::size_t from = 0;;) {
        std::size_t slash = elementPath.find('/', from);
        names.emplace_back(elementPath.substr(from, slash == std::string_view::npos ? std::string_view::npos : slash - from));
        if (slash == std::string_view::npos) break;
        from = slash + 1;
    }
    const Element* target = doc_.root.findChild(names.front());
    if (!target || names.back().empty()) {
        error("no element '" + std::string(elementPath) + "' to evaluate in the document", doc_.root.location, "eval/no-element");
        return std::move(result_);
    }
    auto addOutput = [&](const std::string& name, const Binding& b) {
        if (b.reg < 0) {
            error("output '" + name + "' is " + withArticle(b.type) + ": mxkit evaluates data outputs, which have a value per point",
                  target->location, "eval/not-data");
            return;
        }
        program_.outputs.push_back(ProgramOutput{name, b.type, b.reg});
    };
    const Scope* scope = &root;
    std::string graphPath;
    for (std::size_t i = 1; i < names.size(); ++i) {
        const Element& graph = *target;
        graphPath += (graphPath.empty() ? "" : "/") + std::string(graph.name());
        if (!graph.is("nodegraph")) {
            error("no element '" + std::string(elementPath) + "' to evaluate in the document: '" + graphPath +
                      "' is no nodegraph",
                  graph.location, "eval/no-element");
            return std::move(result_);
        }
        std::string_view nd = graph.attribute("nodedef");
        if (i == 1 && !nd.empty()) {
            // A functional graph evaluated on its own: its interface takes the nodedef's defaults.
            const Element* nodedef = defs_.findNodeDef(nd);
            if (!nodedef) {
                error("nodegraph '" + graphPath + "' implements nodedef '" + std::string(nd) + "', which does not exist",
                      graph.location, "eval/no-nodedef");
                return std::move(result_);
            }
            Scope& g = newScope();
            g.container = &graph;
            g.path = {&doc_.root, &graph};
            g.parent = &root;
            g.prefix = graphPath + "/";
            g.documentFile = graph.location.path();
            g.ns = activeNamespace(g.path);
            g.functional = true;
            g.nodedef = nodedef;
            g.instanceScope = &root;
            scope = &g;
        } else {
            scope = &compoundScope(graph, *scope);
        }
        target = graph.findChild(names[i]);
        if (!target) {
            error("nodegraph '" + graphPath + "' has no element '" + names[i] + "'", graph.location, "eval/no-element");
            return std::move(result_);
        }
    }

    if (target->is("output")) {
        std::optional<Binding> b = compileGraphOutput(*target, *scope, 0);
        if (b) addOutput(std::string(target->name()), *b);
    } else if (target->is("nodegraph")) {
        const Scope& g = compoundScope(*target, *scope);
        for (const Element* out : target->childElements("output")) {
            if (!output.empty() && out->name() != output) continue;
            std::optional<Binding> b = compileGraphOutput(*out, g, 0);
            if (b) addOutput(std::string(out->name()), *b);
        }
    } else if (target->is("nodedef") || target->is("input") || target->is("typedef") ||
               target->is("implementation")) {
        error("'" + std::string(elementPath) + "' is a <" + target->category + ">, which has no value to evaluate",
              target->location, "eval/no-element");
    } else {
        std::optional<NodeResult> r = compileNode(*target, *scope, 0);
        if (r) {
            for (std::size_t i = 0; i < r->names.size(); ++i) {
                if (!output.empty() && r->names[i] != output) continue;
                addOutput(r->names[i], outputBinding(*r, i));
            }
        }
    }
    if (!hasErrors(result_.diagnostics) && program_.outputs.empty()) {
        error("'" + std::string(elementPath) + "' has no output" + (output.empty() ? std::string() : " '" + std::string(output) + "'"),
              target->location, "eval/no-element");
    }
    if (hasErrors(result_.diagnostics)) return std::move(result_);
    for (const ProgramOutput& o : program_.outputs)
        program_.readsGeometry = program_.readsGeometry || !isConstant(o.reg);
    result_.program = std::move(program_);
    return std::move(result_);
}

}  // namespace

CompileResult compile(const Document& document, std::string_view elementPath, std::string_view output,
                      const DefinitionLookup& definitions, const CompileOptions& options) {
    CompileResult result;
    auto work = [&] {
        Compiler compiler(document, definitions, options);
        char top = 0;  // near the top of the new stack: what lies below it is the room left
        compiler.limitStack(reinterpret_cast<std::uintptr_t>(&top) - (kCompilerStack - kStackReserve));
        result = compiler.run(elementPath, output);
    };
    if (!runOnOwnStack(kCompilerStack, work)) {
        // No thread to be had: compile on the caller's stack, without the stack check (its size is unknown).
        result = Compiler(document, definitions, options).run(elementPath, output);
    }
    return result;
}

}  // namespace mxkit::eval
