#include "mxkit/bake/baker.h"

#include "mxkit/library/core_libraries.h"

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <thread>
#include <tuple>

#include "mxkit/bake/baked_document.h"
#include "mxkit/bake/naming.h"
#include "mxkit/bake/preview.h"
#include "mxkit/io/pending_files.h"
#include "mxkit/bake/tile_renderer.h"
#include "mxkit/bake/mesh_surface.h"
#include "mxkit/bake/udims.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/texture.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/flatten/filenames.h"
#include "mxkit/flatten/inline_includes.h"
#include "mxkit/flatten/unused_definitions.h"
#include "mxkit/image/image_io.h"
#include "mxkit/io/writer.h"
#include "mxkit/model/wording.h"
#include "mxkit/semantics/connections.h"
#include "mxkit/semantics/inheritance.h"
#include "mxkit/semantics/resolution.h"

namespace mxkit::bake {

namespace {

std::string humanBytes(double bytes) {
    const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB"};
    int u = 0;
    while (bytes >= 1024.0 && u < 5) {
        bytes /= 1024.0;
        ++u;
    }
    return u == 0 ? fmt::format("{:.0f} {}", bytes, units[u]) : fmt::format("{:.1f} {}", bytes, units[u]);
}

Diagnostic makeError(std::string code, std::string message, SourceLocation location) {
    Diagnostic d;
    d.severity = Severity::Error;
    d.code = std::move(code);
    d.message = std::move(message);
    d.location = std::move(location);
    return d;
}

// Types an <image> node can return.
bool isImageType(std::string_view type) {
    return type == "float" || type == "color3" || type == "color4" || type == "vector2" || type == "vector3" ||
           type == "vector4";
}

// A constant as a MaterialX value string of `type`.
std::string formatConstant(const std::vector<float>& value, std::string_view type) {
    if (type == "boolean") return value.at(0) != 0.0f ? "true" : "false";
    if (type == "integer") return fmt::format("{}", static_cast<long>(value.at(0)));
    std::string out;
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? ", " : "") + fmt::format("{}", value[i]);
    return out;
}

// One program to bake: a shader input connected to a graph, or the single element of a node bake.
// Where a shader is: the graph holding it (the document root, or a top-level nodegraph), and for a shader of
// an implementation graph the material node instancing that graph (semantics/resolution.h: MaterialShader)
// with the graph holding that node.
struct Place {
    const Element* graph = nullptr;
    const Element* instance = nullptr;
    const Element* instanceGraph = nullptr;
};

struct Item {
    std::string material, input, type;
    std::string output;               // a single bake's output of a multi-output node
    const Element* shader = nullptr;  // null for a single bake
    Place place;                      // where the shader is
    SourceLocation location;
    std::optional<eval::Program> program;
    bool folded = false;
    std::vector<float> constant;
    // A world-space normal input (its nodedef default is the geometric normal): baked in tangent space,
    // encoded 0.5 n + 0.5, and decoded by a normalmap node in the baked document, as MaterialX does.
    bool normalMap = false;
    // Another input of the same shader connected to the same output: this one reads that one's image.
    std::optional<std::size_t> sharesWith;
};

// The evaluator's warning that a texture cannot be read, as the bake's error: the default is not used,
// unless --allow-missing.
std::string bakeErrorOf(const Diagnostic& missing) {
    return eval::missingTextureProblem(missing) + "; a bake needs its textures (--allow-missing bakes the default value instead)";
}

// Whether `input` of `shader` takes a world-space normal: its nodedef input defaults to the geometric
// normal (standard_surface's normal and coat_normal, open_pbr_surface's geometry_normal, ...).
bool isNormalInput(const Element& shader, std::string_view input, const DocumentDefinitions& definitions) {
    std::string why;
    DocumentDefinitions::Found found = definitions.nodedefFor(shader, why);
    if (!found) return false;
    for (const PortDef& port : definitions.allInputs(*found.nodedef))
        if (port.name == input && port.type == "vector3" && port.element) {
            std::string_view geomprop = port.element->attribute("defaultgeomprop");
            return geomprop == "Nworld" || geomprop == "Nobject";
        }
    return false;
}

struct Job {
    std::size_t item;  // kMaskJob: the tile's coverage mask
    UdimTile tile;
    std::filesystem::path destination;
    std::string documentFile;  // the file as the baked document names it ("<UDIM>" where tiled)
};

constexpr std::size_t kMaskJob = static_cast<std::size_t>(-1);

// The coverage mask of one tile of `grid`: 1 where the texel map (null on the flat quad: everywhere) says
// a triangle covers the texel centre, 0 on padding and empty texels, written tile by tile.
bool writeMask(ImageWriter& writer, const TileGrid& grid, const mesh::TexelMap* texels, std::string& error) {
    for (int index = 0; index < grid.count(); ++index) {
        Tile tile;
        tile.index = index;
        placeTile(grid, tile, 1);
        for (int y = 0; y < tile.height; ++y)
            for (int x = 0; x < tile.width; ++x)
                tile.texels[std::size_t(y) * std::size_t(grid.tileSize) + std::size_t(x)] =
                    !texels || texels->state[texels->index(tile.x + x, tile.y + y)] == mesh::TexelState::Covered ? 1.0f : 0.0f;
        if (!writer.write(tile, error)) return false;
    }
    return true;
}

// A file name of a single bake's -o with `suffix` before its first '.' ("wood.<UDIM>.png" -> "wood_coverage.<UDIM>.png").
std::string withSuffix(const std::string& name, const std::string& suffix) {
    const std::size_t dot = name.find('.', 1);
    return dot == std::string::npos ? name + suffix : name.substr(0, dot) + suffix + name.substr(dot);
}


// What the connection of an input of a shader at `place` asks to compile: (element path, output); nothing
// when it is not connected to a node, a nodegraph output or an output of the document or the graph
// (semantics/connections.h). An input connected to the interface of its graph (a compound nodegraph's
// inputs, or the document's top-level inputs) asks for what that interface input is connected to, at the
// document's level, as MaterialX follows an interface input only when it names a node or nodegraph itself;
// in an implementation graph, for what the instance's input of that name is connected to. An interface
// input holding a value is taken over by makeBakedDocument.
std::optional<std::pair<std::string, std::string>> compileTarget(const Element& input, const Place& place,
                                                                 const Element& root, const GraphNodes& nodes,
                                                                 bool throughInterface = true) {
    const Element& graph = *place.graph;
    std::string prefix = &graph == &root ? std::string() : std::string(graph.name()) + "/";
    Connection c = connectionOf(input, graph, root, nodes);
    switch (c.kind) {
        case Connection::Kind::Node: return std::pair{prefix + std::string(c.node->name()), std::string(c.outputName)};
        case Connection::Kind::GraphOutput: {
            // A nodegraph nested in the shader's graph is compiled inside it: its path goes through that graph.
            const bool nested = &graph != &root && nodes.nodeGraph(graph, c.nodeGraph->name()) == c.nodeGraph;
            return std::pair{(nested ? prefix : std::string()) + std::string(c.nodeGraph->name()) + "/" +
                                 std::string(c.output->name()),
                             std::string()};
        }
        case Connection::Kind::DocumentOutput: {
            bool inGraph = false;
            for (const Element& o : graph.children) inGraph = inGraph || &o == c.output;
            return std::pair{(inGraph ? prefix : std::string()) + std::string(c.output->name()), std::string()};
        }
        case Connection::Kind::Interface:
            if (!throughInterface) return std::nullopt;
            if (place.instance && graph.hasAttribute("nodedef")) {
                for (const Element* in : place.instance->childElements("input"))
                    if (in->name() == c.interfaceName) return compileTarget(*in, Place{place.instanceGraph}, root, nodes);
                return std::nullopt;
            }
            if (const Element* iface = nodes.interfaceInput(graph, c.interfaceName))
                return compileTarget(*iface, Place{&root}, root, nodes, false);
            return std::nullopt;
        default: return std::nullopt;
    }
}

// A shader to bake: the material it is baked for ($MATERIAL), the node, and where it is. A shader of an
// implementation graph is one per instance: each instance binds the graph's interface its own way.
struct Shader {
    std::string material;
    const Element* shader = nullptr;
    Place place;
    bool operator<(const Shader& o) const {
        return std::tie(shader, place.instance) < std::tie(o.shader, o.place.instance);
    }
};

// What the interfacenames of a shader at `place` read (BakedShader::interface): the inputs of the graph
// holding it (`holder`, its copy in the baked document's source), or of the document for a top-level shader;
// in an implementation graph, the instance's inputs, then its nodedef's.
std::vector<ElementPath> interfaceOf(const Place& place, const Element* holder, const Document& document,
                                     const DocumentDefinitions& definitions) {
    std::vector<ElementPath> interface;
    if (place.instance && place.graph->hasAttribute("nodedef")) {
        ElementPath around{&document.root};
        if (place.instanceGraph && place.instanceGraph != &document.root) around.push_back(place.instanceGraph);
        around.push_back(place.instance);
        for (const Element* in : place.instance->childElements("input")) {
            interface.push_back(around);
            interface.back().push_back(in);
        }
        std::string why;
        if (DocumentDefinitions::Found found = definitions.nodedefFor(*place.instance, why))
            for (const PortDef& p : definitions.allInputs(*found.nodedef)) {
                if (!p.element) continue;
                ElementPath path;
                if (found.set == &definitions.own()) path.push_back(&document.root);
                path.push_back(found.nodedef->element);
                path.push_back(p.element);
                interface.push_back(std::move(path));
            }
        return interface;
    }
    const Element* graph = place.graph == &document.root ? nullptr : holder;
    for (const Element& c : graph ? graph->children : document.root.children)
        if (isInterfacePort(c)) {
            interface.push_back(graph ? ElementPath{&document.root, graph} : ElementPath{&document.root});
            interface.back().push_back(&c);
        }
    return interface;
}

// What the baked document takes over from the source, with every filename value made absolute by flatten's
// rebaseFilenames (fileprefix folded, each value located from the file its element came from), so that it
// names the same file from the baked document's folder: the shader nodes and materials, and, when a shader
// is the document's own, every definition of the source (XIncludes expanded, core library files left out).
Document takenFromSource(const Document& source, const std::vector<const Element*>& elements, bool definitions,
                         const SearchPath& searchPath, Diagnostics& diagnostics) {
    Document taken;
    taken.file = source.file;
    taken.root = makeElement("materialx");
    for (const Attribute& a : source.root.attributes) taken.root.setAttribute(a.name, a.value);
    for (const Element* e : source.root.childElements()) {
        // The document's own interface (top-level inputs), which a top-level shader's interfacename reads.
        if (isInterfacePort(*e)) {
            taken.root.addChild(*e);
            continue;
        }
        // A core library file the source XIncluded is loaded by every reader anyway (as mxflatten drops
        // such includes). Only the library roots tell: a TestSuite folder named pbrlib/ holds none, so the
        // path is made absolute, not taken as written.
        if (!definitions || !isDefinitionElement(*e)) continue;
        std::error_code ec;
        const std::filesystem::path file = std::filesystem::absolute(e->location.path(), ec);
        if (e->location.path().empty() || !isCoreInclude(file.string(), file, searchPath)) taken.root.addChild(*e);
    }
    for (const Element* e : elements) taken.root.addChild(*e);
    rebaseFilenames(taken, searchPath, diagnostics);
    return taken;
}

// The definitions of `taken` put in front of the baked document; flatten's dropUnusedDefinitions then
// removes what no baked node uses (it follows nodedef inheritance and, transitively, the nodegraphs
// implementing them).
void carryDefinitions(Document& taken, Document& baked, const LibrarySet& libraries) {
    std::vector<Element> definitions;
    for (Element& e : taken.root.children)
        if (isDefinitionElement(e)) definitions.push_back(std::move(e));
    baked.root.children.insert(baked.root.children.begin(), std::make_move_iterator(definitions.begin()),
                               std::make_move_iterator(definitions.end()));
    dropUnusedDefinitions(baked, libraries);
}

// After a failure nothing was renamed into place: the report must not list images as written.
void dropWrittenImages(BakeResult& result) {
    std::vector<BakedOutput> kept;
    for (BakedOutput& o : result.outputs)
        if (o.folded) kept.push_back(std::move(o));
    result.outputs = std::move(kept);
}

}  // namespace

std::optional<std::string> checkImageSize(int width, int height) {
    if (width <= 0 || height <= 0) return fmt::format("the image size {}x{} is not positive", width, height);
    const double bytes = double(width) * double(height) * 4.0 * 4.0;
    if (width > kMaxImageSide || height > kMaxImageSide || bytes > double(kMaxImageBytes))
        return fmt::format("a {}x{} image is too large: its pixels would need {} in memory as float RGBA ({} at 8 bits); "
                           "mxbake bakes up to {} texels a side and {} of pixel data",
                           width, height, humanBytes(bytes), humanBytes(bytes / 16.0), kMaxImageSide,
                           humanBytes(double(kMaxImageBytes)));
    return std::nullopt;
}

std::optional<std::string> checkBakeOptions(const BakeOptions& o) {
    if (auto size = checkImageSize(o.width, o.height)) return size;
    if (o.samples < 1 || o.samples > 64) return fmt::format("--samples {} is outside 1..64", o.samples);
    if (o.padding < 0 || o.padding > 1024) return fmt::format("--padding {} is outside 0..1024", o.padding);
    if (o.threads < 0) return fmt::format("--threads {} is negative", o.threads);
    if (o.shardCount < 1 || o.shardIndex < 0 || o.shardIndex >= o.shardCount)
        return fmt::format("--shard {}/{} is not I/N with 0 <= I < N", o.shardIndex, o.shardCount);
    if (o.output.empty()) return std::string("no output: give -o PATH");
    if (!o.elementOutput.empty() && o.element.empty())
        return fmt::format("--node-output {} needs the ELEMENT whose output it is", o.elementOutput);
    if (o.format && o.depth && !formatSupports(*o.format, *o.depth))
        return fmt::format("{} images cannot hold --depth {}", extensionOf(*o.format), bitDepthName(*o.depth));
    if (o.udims && o.udims->empty()) return std::string("--udims names no tile");
    if (o.udims)
        for (int n : *o.udims)
            if (!udimTile(n)) return fmt::format("{} is not a UDIM tile number", n);
    return std::nullopt;
}

BakeResult bake(const Document& document, const LibrarySet& libraries, const BakeOptions& options) {
    BakeResult result;
    auto usage = [&](std::string message) {
        result.diagnostics.push_back(makeError("bake/usage", std::move(message), {}));
        result.status = BakeResult::Status::Usage;
        return result;
    };
    auto fail = [&](Diagnostic d) {
        result.diagnostics.push_back(std::move(d));
        result.status = BakeResult::Status::Failed;
    };
    if (auto problem = checkBakeOptions(options)) return usage(*problem);

    SearchPath noPaths;
    const SearchPath& searchPath = options.searchPath ? *options.searchPath : noPaths;
    eval::LibraryLookup lookup(document, libraries);
    eval::CompileOptions compileOptions;
    compileOptions.searchPath = &searchPath;

    // What to bake: materials (each with its shaders), one shader, or one node or graph output.
    std::vector<const Element*> materials;
    std::vector<Shader> shaders;
    std::vector<Item> items;
    bool single = false;
    if (options.element.empty()) {
        for (const Element* e : document.root.childElements())
            if (e->type() == "material") materials.push_back(e);
        if (materials.empty()) return usage(fmt::format("{}: the document has no material to bake; name an element", document.path()));
    } else {
        const Element* top = document.root.findChild(options.element.substr(0, options.element.find('/')));
        if (!top) return usage(fmt::format("{}: no element '{}' in the document", document.path(), options.element));
        const bool group = options.element.find('/') == std::string::npos &&
                           (top->type() == "material" || isShaderType(top->type()));
        if (group && !options.elementOutput.empty())
            return usage(fmt::format("--node-output names an output of a node, but '{}' is a {} bake", options.element,
                                     top->type() == "material" ? "material" : "shader"));
        if (options.element.find('/') == std::string::npos && top->type() == "material") {
            materials.push_back(top);
        } else if (options.element.find('/') == std::string::npos && isShaderType(top->type())) {
            shaders.push_back(Shader{std::string(top->name()), top, Place{&document.root}});
        } else {
            single = true;
            Item item;
            item.output = options.elementOutput;
            item.material = options.element;
            item.location = top->location;
            items.push_back(std::move(item));
        }
    }
    // The baked document relies on the standard libraries and carries the document's own definitions that
    // its shaders need (takenFromSource, carryDefinitions); a shader whose nodedef only a studio library
    // (--library) has, or that has none, cannot be carried over.
    const DocumentDefinitions& definitions = lookup.definitions();
    // The material node whose inputs name each material's shaders: the material itself, or for a material of
    // a nodedef the document implements with a graph, the material node inside that graph. (Found through
    // definitions indexing the document itself, so that what they give is the document's elements.)
    struct MaterialNode {
        const Element* node;
        const Element* graph;
        const Element* instance;  // the material instancing the graph that holds `node`, if any
    };
    std::vector<MaterialNode> materialNodes;
    const DocumentDefinitions inPlace(document, libraries, DocumentDefinitions::Borrow{});
    for (const Element* m : materials) {
        std::vector<const Element*> unresolved;
        MaterialNode node{m, &document.root, nullptr};
        // The material node itself: a material-typed output stands for the node it names.
        const Element* materialNode = m;
        if (m->is("output"))
            if (Connection c = connectionOf(*m, document.root, document.root, GraphNodes{}); c.kind == Connection::Kind::Node)
                materialNode = c.node;
        for (const MaterialShader& s : materialShaders(*m, document.root, &unresolved, &inPlace)) {
            // A shader found through the material's implementation graph reads the material's inputs.
            const Element* instance =
                s.material != materialNode && s.materialGraph->hasAttribute("nodedef") ? materialNode : nullptr;
            shaders.push_back(Shader{std::string(m->name()), s.shader, Place{s.graph, instance, &document.root}});
            if (node.node == m) node = {s.material, s.materialGraph, instance};
        }
        materialNodes.push_back(node);
        for (const Element* in : unresolved)
            fail(makeError("bake/no-shader", fmt::format("material '{}': its input '{}' names no shader node", m->name(), in->name()),
                           in->location));
    }
    bool ownShaders = false;
    std::set<const Element*> rejected;
    for (const Shader& s : shaders) {
        const Element* shader = s.shader;
        std::string why;
        DocumentDefinitions::Found found = definitions.nodedefFor(*shader, why);
        if (!found) {
            fail(makeError("bake/no-nodedef", fmt::format("shader '{}': {}", shader->name(), why), shader->location));
            rejected.insert(shader);
        } else if (found.set == &definitions.own()) {
            ownShaders = true;
        } else if (!isInCoreLibrary(libraries, found.nodedef->element)) {
            fail(makeError("bake/custom-shader",
                           fmt::format("shader '{}' uses nodedef '{}' of a library that is not standard: the baked document "
                                       "could not be read without that library; XInclude its definitions in the document "
                                       "to carry them into the baked document",
                                       shader->name(), found.nodedef->name),
                           shader->location));
            rejected.insert(shader);
        }
    }
    std::set<Shader> collected;
    GraphNodes nodes;
    for (const Shader& s : shaders) {
        const std::string& name = s.material;
        const Element* shader = s.shader;
        const Element* graph = s.place.graph;
        // A shader shared by several materials is baked once, named after the first of them.
        if (rejected.count(shader) || !collected.insert(s).second) continue;
        // Inputs connected to the same output (marble's base_color and subsurface_color) share one image,
        // as MaterialX's baker bakes each connected output once.
        std::map<std::tuple<std::string, std::string, std::string, bool>, std::size_t> baked;
        for (const Element* in : shader->childElements("input")) {
            auto target = compileTarget(*in, s.place, document.root, nodes);
            if (!target) {
                // An interface input with only a defaultgeomprop stands for a geometric node, which nothing
                // here bakes; leaving it out would give the shader its nodedef default instead.
                Connection c = connectionOf(*in, *graph, document.root, nodes);
                const Element* iface =
                    c.kind == Connection::Kind::Interface ? nodes.interfaceInput(*graph, c.interfaceName) : nullptr;
                if (iface && defaultOf(*iface).kind == PortDefault::Kind::GeomProp)
                    fail(makeError("bake/interface",
                                   fmt::format("shader '{}': input '{}' reads interface input '{}' of nodegraph '{}', which "
                                               "has only a defaultgeomprop: that cannot be baked yet; connect it to a node",
                                               shader->name(), in->name(), iface->name(), graph->name()),
                                   in->location));
                continue;
            }
            Item item;
            item.material = name;
            item.input = std::string(in->name());
            item.type = std::string(in->type());
            item.shader = shader;
            item.place = s.place;
            item.location = in->location;
            item.normalMap = item.type == "vector3" && isNormalInput(*shader, item.input, definitions);
            auto [first, fresh] = baked.try_emplace({target->first, target->second, item.type, item.normalMap}, items.size());
            if (!fresh) item.sharesWith = first->second;
            items.push_back(std::move(item));
        }
    }

    // Compile everything before writing anything.
    std::set<std::string> reportedMissing;
    for (Item& item : items) {
        if (item.sharesWith) continue;
        std::string path, output;
        if (item.shader) {
            auto connection = compileTarget(*item.shader->findChild(item.input), item.place, document.root, nodes);
            path = connection->first;
            output = connection->second;
        } else {
            path = options.element;
            output = item.output;
        }
        eval::CompileResult compiled = eval::compile(document, path, output, lookup, compileOptions);
        for (Diagnostic& d : compiled.diagnostics) {
            if (eval::isMissingTexture(d)) {
                // A node shared by several programs reports its file once.
                if (!reportedMissing.insert(d.location.str() + "\n" + d.message).second) continue;
                result.missing.push_back(d);
                if (!options.allowMissing) {
                    d.severity = Severity::Error;
                    d.code = "bake/missing-texture";
                    d.message = bakeErrorOf(d);
                }
            }
            if (d.severity == Severity::Error) result.status = BakeResult::Status::Failed;
            result.diagnostics.push_back(std::move(d));
        }
        if (!compiled.program) continue;
        if (compiled.program->outputs.size() != 1) {
            std::string names;
            for (const eval::ProgramOutput& o : compiled.program->outputs) names += (names.empty() ? "" : ", ") + o.name;
            const Element* top = document.root.findChild(path);
            const bool graph = top && top->is("nodegraph");
            fail(makeError("bake/outputs",
                           fmt::format("'{}' has {} outputs ({}); name one: {}", path, compiled.program->outputs.size(), names,
                                       graph ? fmt::format("'{}/{}'", path, compiled.program->outputs[0].name)
                                             : fmt::format("--node-output {}", compiled.program->outputs[0].name)),
                           item.location));
            continue;
        }
        if (item.type.empty()) item.type = compiled.program->outputs[0].type;
        item.constant = compiled.program->constantValue(0);
        // A single bake asked for an image file: it is written even when the graph is uniform, unless the
        // type cannot be an image (integer, boolean, matrices), whose uniform value is reported instead.
        item.folded = options.foldConstants && !item.constant.empty() && !(single && isImageType(item.type));
        if (!item.folded && !isImageType(item.type)) {
            fail(makeError("bake/type",
                           item.constant.empty()
                               ? fmt::format("'{}' varies over the surface, but {} cannot be stored in an image", path,
                                             withArticle(item.type))
                               : fmt::format("'{}' is {}, which cannot be stored in an image", path, withArticle(item.type)),
                           item.location));
            continue;
        }
        item.program = std::move(compiled.program);
    }
    if (result.status != BakeResult::Status::Ok) return result;
    image::BackgroundLoad pluginLoad;
    for (Item& item : items)
        if (item.sharesWith) {
            item.folded = items[*item.sharesWith].folded;
            item.constant = items[*item.sharesWith].constant;
        }

    // Formats, names and UDIM tiles.
    ImageFormat format = options.format.value_or(ImageFormat::Png);
    if (single && !options.format) {
        std::optional<ImageFormat> fromPath = imageFormatOfPath(options.output);
        if (!fromPath) return usage(fmt::format("cannot tell the image format of '{}' from its extension; give --format", options.output.string()));
        format = *fromPath;
    }
    BitDepth depth = options.depth.value_or(defaultBitDepth(format));
    if (!formatSupports(format, depth))
        return usage(fmt::format("{} images cannot hold --depth {}", extensionOf(format), bitDepthName(depth)));
    if (options.coverageMask && (format == ImageFormat::Exr || format == ImageFormat::Jpeg))
        return usage(fmt::format("--coverage-mask writes exact 8-bit single-channel images, which {} cannot hold ({}); bake to "
                                 "png or tif",
                                 extensionOf(format), format == ImageFormat::Exr ? "it stores half or float" : "it is lossy"));
    // Images will be written: the image plugin, when they or the preview need it, loads while the rest is
    // set up and the first tiles render.
    for (const Item& item : items)
        if (item.program && !item.folded &&
            (image::writesThroughImagePlugin(std::string(extensionOf(format))) || !options.preview.empty()))
            pluginLoad.start();
    if (!options.preview.empty()) {
        if (options.shardCount > 1)
            return usage("--preview shows the whole bake, but a shard writes only part of it; make the preview in an unsharded run");
        if (auto problem = checkPreviewPath(options.preview, single ? options.output.parent_path() : options.output))
            return usage(*problem);
    }

    UdimPlan plan;
    if (options.mesh && !options.udims) {
        mesh::TileListResult fromMesh = mesh::meshTiles(*options.mesh);
        if (!fromMesh.error.empty()) return usage("--mesh: " + fromMesh.error);
        for (const mesh::UdimTile& t : fromMesh.tiles) plan.tiles.push_back(*udimTile(t.number()));
        // One tile at 1001 is an ordinary image, as without a mesh.
        plan.source = plan.tiles.size() == 1 && plan.tiles[0].udim == 1001 ? "default" : "mesh";
    } else if (options.udims) {
        for (int n : *options.udims) plan.tiles.push_back(*udimTile(n));
        plan.source = "--udims";
    } else {
        plan = autoUdims(document, searchPath);
    }
    result.udimSource = plan.source;
    const bool tiled = plan.tiled();

    std::string nameTemplate = options.nameTemplate.empty() ? defaultNameTemplate(tiled) : options.nameTemplate;
    if (!single)
        if (auto problem = checkNameTemplate(nameTemplate, tiled)) return usage(*problem);
    std::error_code statError;
    if (!single && imageFormatOfPath(options.output) && !std::filesystem::is_directory(options.output, statError))
        return usage(fmt::format("-o '{}' names an image file, but baking materials writes a folder of images; give a folder "
                                 "(or an ELEMENT such as graph/out for one image)",
                                 options.output.string()));
    const std::string outputName = options.output.filename().string();
    if (single && tiled && outputName.find("<UDIM>") == std::string::npos)
        return usage(fmt::format("the bake covers UDIM tiles ({}), so -o needs '<UDIM>' in its file name", plan.source));

    std::string working(workingColorSpace(document.root));
    eval::ColorTransformResult toSrgb = eval::colorTransform(working, "srgb_texture");
    if (!toSrgb) return usage(fmt::format("{}: the document's colorspace: {}", document.path(), toSrgb.error));

    std::string stem = document.path().empty() ? std::string("document") : std::filesystem::path(document.path()).stem().string();
    if (!options.element.empty()) stem += "_" + options.element;

    std::vector<Job> jobs;
    std::map<std::filesystem::path, std::string> claimed;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (!items[i].program || items[i].folded) continue;
        for (const UdimTile& tile : plan.tiles) {
            Job job{i, tile, {}, {}};
            const std::string udim = tiled ? std::to_string(tile.udim) : std::string();
            if (single) {
                std::string name = outputName;
                if (tiled) name.replace(name.find("<UDIM>"), 6, udim);
                job.destination = options.output.parent_path() / name;
            } else {
                NameFields fields{items[i].material, items[i].input, udim, std::string(extensionOf(format))};
                job.destination = options.output / expandNameTemplate(nameTemplate, fields);
                fields.udim = "<UDIM>";
                job.documentFile = expandNameTemplate(nameTemplate, fields);
            }
            std::string who = items[i].material + (items[i].input.empty() ? "" : "." + items[i].input);
            if (auto [it, fresh] = claimed.emplace(job.destination, who); !fresh)
                return usage(fmt::format("'{}' and '{}' would both be written to '{}'; change --name", it->second, who,
                                         job.destination.string()));
            jobs.push_back(std::move(job));
        }
    }
    if (options.coverageMask)
        for (const UdimTile& tile : plan.tiles) {
            Job job{kMaskJob, tile, {}, {}};
            const std::string udim = tiled ? std::to_string(tile.udim) : std::string();
            if (single) {
                std::string name = withSuffix(outputName, "_coverage");
                if (tiled) name.replace(name.find("<UDIM>"), 6, udim);
                job.destination = options.output.parent_path() / name;
            } else {
                job.destination = options.output / expandNameTemplate(nameTemplate, {stem, "coverage", udim, std::string(extensionOf(format))});
            }
            std::string who = "the coverage mask";
            if (auto [it, fresh] = claimed.emplace(job.destination, who); !fresh)
                return usage(fmt::format("'{}' and '{}' would both be written to '{}'; change --name", it->second, who,
                                         job.destination.string()));
            jobs.push_back(std::move(job));
        }
    if (!options.preview.empty()) {
        // The same file under two spellings (./a.png, a.png) is the same file.
        auto same = [](const std::filesystem::path& a, const std::filesystem::path& b) {
            std::error_code e1, e2;
            return std::filesystem::absolute(a, e1).lexically_normal() == std::filesystem::absolute(b, e2).lexically_normal();
        };
        for (const auto& [path, who] : claimed)
            if (same(path, options.preview))
                return usage(fmt::format("--preview '{}' is where {} is written; give the preview another name",
                                         options.preview.string(), who));
    }
    // A shard takes every N-th image tile; folded constants and the baked document cost nothing and are
    // produced by every shard.
    std::vector<Job> mine;
    for (std::size_t j = 0; j < jobs.size(); ++j)
        if (static_cast<int>(j % static_cast<std::size_t>(options.shardCount)) == options.shardIndex) mine.push_back(jobs[j]);

    PendingFiles pending;
    // The preview is claimed before anything is rendered: a folder it cannot be written to is a usage error
    // found up front, not after the whole bake (and before the output folder is made).
    std::optional<std::filesystem::path> previewTemporary;
    std::error_code previewFolderError;
    if (!options.preview.empty() &&
        std::filesystem::is_directory(options.preview.parent_path().empty() ? "." : options.preview.parent_path(), previewFolderError)) {
        previewTemporary = pending.reserve(options.preview);
        std::ofstream probe(*previewTemporary, std::ios::binary | std::ios::trunc);
        if (!probe) return usage(fmt::format("--preview '{}' cannot be written: {}", options.preview.string(), std::strerror(errno)));
    }
    std::error_code ec;
    std::filesystem::path folder = single ? options.output.parent_path() : options.output;
    if (!folder.empty() && !std::filesystem::is_directory(folder, ec)) {
        std::filesystem::create_directories(folder, ec);
        if (ec) return usage(fmt::format("cannot create the output folder '{}': {}", folder.string(), ec.message()));
    }
    if (!options.preview.empty() && !previewTemporary) previewTemporary = pending.reserve(options.preview);  // in the folder just made

    const int threads = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    TileGrid grid{options.width, options.height, kDefaultTileSize};
    const std::size_t tilesTotal = mine.size() * static_cast<std::size_t>(grid.count());
    std::size_t tilesDone = 0;
    std::map<std::filesystem::path, std::filesystem::path> temporaries;  // destination -> its temporary
    std::map<int, double> coverage;                                      // UDIM -> covered fraction

    // A mesh bake's texel maps, each tile's rasterised once for all its outputs.
    std::optional<MeshBakeSurface> surface;
    if (options.mesh) surface.emplace(*options.mesh, options.width, options.height, options.padding, options.toWorld, threads);
    const mesh::TexelMap* texels = nullptr;
    for (const Job& job : mine) {
        auto start = std::chrono::steady_clock::now();
        if (surface) {
            texels = &surface->texels(mesh::UdimTile{job.tile.u, job.tile.v});
            if (!coverage.count(job.tile.udim))
                coverage[job.tile.udim] = double(texels->count(mesh::TexelState::Covered)) / (double(options.width) * double(options.height));
        }
        const double covered = options.mesh ? coverage[job.tile.udim] : 1.0;
        if (job.item == kMaskJob) {
            ImageSpecification spec;
            spec.width = options.width;
            spec.height = options.height;
            spec.channels = 1;
            spec.format = format;
            spec.depth = BitDepth::Uint8;
            ImageWriter writer;
            std::string error;
            const std::filesystem::path temporary = pending.reserve(job.destination);
            temporaries[job.destination] = temporary;
            if (!writer.open(temporary, spec, error) || !writeMask(writer, grid, texels, error) ||
                !writer.close(error)) {
                fail(makeError("bake/write", fmt::format("{}: {}", job.destination.string(), error), {}));
                break;
            }
            BakedOutput out;
            out.material = stem;
            out.input = "coverage";
            out.type = "float";
            out.path = job.destination;
            out.width = options.width;
            out.height = options.height;
            out.udim = tiled ? job.tile.udim : 0;
            out.coverage = covered;
            out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            result.masks.push_back(std::move(out));
            continue;
        }
        const Item& item = items[job.item];
        const bool color = eval::isColorManagedType(item.type);
        ImageSpecification spec;
        spec.width = options.width;
        spec.height = options.height;
        spec.channels = eval::registerComponents(item.type);
        spec.format = format;
        spec.depth = depth;
        if (item.normalMap) {
            spec.encodeNormal = true;
        } else if (color && isIntegerDepth(depth)) {
            spec.encode = *toSrgb.transform;
            spec.colorspace = "srgb_texture";
        } else if (color) {
            spec.colorspace = working;
        }
        ImageWriter writer;
        std::string error;
        std::filesystem::path temporary = pending.reserve(job.destination);
        temporaries[job.destination] = temporary;
        SourceLocation where = item.location;
        if (!writer.open(temporary, spec, error)) {
            fail(makeError("bake/write", fmt::format("{}: {}", job.destination.string(), error), where));
            break;
        }
        RenderRequest request;
        request.program = &*item.program;
        request.grid = grid;
        request.udimU = job.tile.u;
        request.udimV = job.tile.v;
        request.geometry = options.geometry;
        request.samples = options.samples;
        request.threads = threads;
        request.toWorld = options.toWorld;
        request.tangentSpaceNormal = item.normalMap;
        if (surface) request.surface = surface->surface(*texels);
        request.finishTile = [&writer](Tile& tile) { writer.encode(tile); };
        bool ok = renderTiles(request, [&](const Tile& tile) {
            if (!writer.writeEncoded(tile, error)) return false;
            ++tilesDone;
            if (options.progress) options.progress(tilesDone, tilesTotal);
            return true;
        });
        if (!ok && writer.outOfRange()) {
            std::string what = item.input.empty() ? item.material : fmt::format("{}'s input '{}'", item.material, item.input);
            fail(makeError("bake/range", fmt::format("{} ({}): {}", what, withArticle(item.type), error), where));
            break;
        }
        if (!writer.close(error) || !ok) {
            fail(makeError("bake/write", fmt::format("{}: {}", job.destination.string(), error), where));
            break;
        }
        BakedOutput out;
        out.material = item.material;
        out.input = item.input;
        out.type = item.type;
        out.path = job.destination;
        out.width = options.width;
        out.height = options.height;
        out.udim = tiled ? job.tile.udim : 0;
        out.colorspace = spec.colorspace;
        out.coverage = covered;
        out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        result.outputs.push_back(std::move(out));
    }
    for (const Item& item : items) {
        if (!item.sharesWith || item.folded) continue;
        const Item& first = items[*item.sharesWith];
        for (BakedOutput& o : result.outputs)
            if (!o.folded && o.material == first.material && o.input == first.input) o.sharedBy.push_back(item.input);
    }
    for (const Item& item : items) {
        if (!item.folded) continue;
        BakedOutput out;
        out.material = item.material;
        out.input = item.input;
        out.type = item.type;
        out.folded = true;
        out.value = formatConstant(item.constant, item.type);
        result.outputs.push_back(std::move(out));
    }

    if (result.status == BakeResult::Status::Ok && !single) {
        std::vector<const Element*> copies;
        std::set<const Element*> seen;
        // Shaders inside a nodegraph are taken with their graph, so that the copied materials still reach
        // them (materialShaders on the copy); makeBakedDocument moves them to the top level.
        for (const Shader& s : shaders) {
            const Element* copy = s.place.graph == &document.root ? s.shader : s.place.graph;
            if (seen.insert(copy).second) copies.push_back(copy);
        }
        for (const MaterialNode& m : materialNodes) {
            const Element* copy = m.graph == &document.root ? m.node : m.graph;
            if (seen.insert(copy).second) copies.push_back(copy);
        }
        Document taken = takenFromSource(document, copies, ownShaders, searchPath, result.diagnostics);
        // Each material as the baked document states it: named as the source's, the node and inputs of the
        // material node that names its shaders (a surfacematerial for one of the document's own material
        // nodedefs, whose node the baked document does not define).
        std::vector<BakedMaterial> takenMaterials;
        for (std::size_t i = 0; i < materials.size(); ++i) {
            const auto& [node, graph, instance] = materialNodes[i];
            const Element* holder = graph == &document.root ? &taken.root : taken.root.findChild(graph->name());
            takenMaterials.push_back({std::string(materials[i]->name()), holder ? holder->findChild(node->name()) : nullptr,
                                      graph == &document.root ? nullptr : holder, instance});
        }
        std::vector<BakedShader> baked;
        std::set<Shader> bakedShaders;
        for (const Shader& source : shaders) {
            if (!bakedShaders.insert(source).second) continue;
            const Element* shader = source.shader;
            const Element* graph = source.place.graph;
            const Element* holder = graph == &document.root ? &taken.root : taken.root.findChild(graph->name());
            BakedShader s;
            s.shader = holder ? holder->findChild(shader->name()) : nullptr;
            s.graph = graph == &document.root ? nullptr : holder;
            s.instance = source.place.instance;
            s.interface = interfaceOf(source.place, holder, document, definitions);
            for (const Item& item : items) {
                if (item.shader != shader || item.place.instance != source.place.instance) continue;
                BakedInput in;
                in.name = item.input;
                in.type = item.type;
                if (item.folded) {
                    in.kind = BakedInput::Kind::Constant;
                    in.value = formatConstant(item.constant, item.type);
                } else if (item.sharesWith) {
                    in.sharesWith = items[*item.sharesWith].input;
                } else {
                    in.normalMap = item.normalMap;
                    for (const Job& job : jobs)
                        if (&items[job.item] == &item) in.file = job.documentFile;
                    if (eval::isColorManagedType(item.type)) in.colorspace = isIntegerDepth(depth) ? "srgb_texture" : working;
                }
                s.inputs.push_back(std::move(in));
            }
            baked.push_back(std::move(s));
        }
        Document bakedDocument = makeBakedDocument(taken, takenMaterials, baked, working);
        if (ownShaders) carryDefinitions(taken, bakedDocument, libraries);
        std::error_code absoluteError;
        writeFilenames(bakedDocument, PathStyle::Relative, std::filesystem::absolute(options.output, absoluteError));
        DocumentText text = writeDocumentToString(bakedDocument);
        const std::filesystem::path docPath = options.output / (stem + "_baked.mtlx");
        if (text.error) fail(*text.error);
        else if (auto problem = pending.writeText(docPath, text.text)) fail(*problem);
        else result.document = docPath;
    }

    if (result.status == BakeResult::Status::Ok && previewTemporary) {
        // Outputs in the report's order, each a line of its tiles; the masks last.
        std::vector<PreviewRow> rows;
        std::map<std::pair<std::string, std::string>, std::size_t> lineOf;
        for (const BakedOutput& o : result.outputs) {
            if (o.folded) continue;
            auto [it, fresh] = lineOf.try_emplace({o.material, o.input}, rows.size());
            if (fresh) rows.emplace_back();
            PreviewImage shown;
            shown.label = (o.input.empty() ? o.material : o.material + "." + o.input) + (o.udim ? " " + std::to_string(o.udim) : "");
            shown.file = temporaries.at(o.path);
            if (o.colorspace == working && !isIntegerDepth(depth)) shown.toDisplay = *toSrgb.transform;
            rows[it->second].push_back(std::move(shown));
        }
        if (!result.masks.empty()) rows.emplace_back();
        for (const BakedOutput& m : result.masks)
            rows.back().push_back(PreviewImage{"coverage" + (m.udim ? " " + std::to_string(m.udim) : std::string()), temporaries.at(m.path), {}});
        if (rows.empty()) {
            fail(makeError("bake/preview", "--preview: the bake wrote no image to show (every input folded to a constant)", {}));
        } else if (auto problem = writePreview(rows, *previewTemporary, result.previewLabelled)) {
            fail(makeError("bake/write", fmt::format("{}: {}", options.preview.string(), *problem), {}));
        } else {
            result.preview = options.preview;
        }
    }

    if (result.status != BakeResult::Status::Ok) {
        pending.discard();
        result.document.reset();
        result.preview.reset();
        result.masks.clear();
        dropWrittenImages(result);
        return result;
    }
    if (auto problem = pending.commit()) {
        fail(*problem);
        result.document.reset();
        result.preview.reset();
        result.masks.clear();
        dropWrittenImages(result);
    }
    return result;
}

}  // namespace mxkit::bake
