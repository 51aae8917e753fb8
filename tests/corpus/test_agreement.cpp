// Agreement of the tools over MaterialX's own documents (every .mtlx below resources/Materials, and the
// project's own of shapes those lack, in tests/data/agreement), with the embedded libraries and the corpus's
// materialx/ folder as search path (the folder MaterialX's own test
// runners resolve "resources/Images/..." against):
//
//  * lint clean => eval compiles: a document mxlint finds no xml/ or spec/ error in compiles every material
//    (each connected shader input, as mxbake compiles it), every nodegraph output and every data-typed
//    top-level output and node;
//  * flattening keeps values: each of those outputs gives the same values at a few fixed points after
//    mxflatten, with and without --flatten-graphs (written to a file and read back, as a user would), and a
//    lint-clean document stays lint clean;
//  * bake = eval: every material bakes, and every data-typed output bakes to an 8x8 float EXR whose texel
//    centres hold what mxeval gives at the same uv (a folded constant: mxeval's value). A material's images
//    are not compared with mxeval themselves: its shader inputs connect to graph outputs and nodes compared
//    here;
//  * a material baked with mxbake's defaults (8-bit PNG) has a baked document that lints clean and, read
//    back with mxeval, gives the float bake's values within 8-bit quantization.
//
// Each check names the failing document, element and reason. The failures understood but not fixed yet are
// listed below with their reason; an entry that no longer fails is reported too, so the list only shrinks.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <unistd.h>

#include "corpus.h"
#include "mxkit/bake/baker.h"
#include "mxkit/bake/tile_renderer.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/flatten/flatten.h"
#include "mxkit/image/image_io.h"
#include "mxkit/lint/linter.h"
#include "mxkit/lint/rules/spec/spec_graph.h"
#include "mxkit/model/value.h"
#include "mxkit/resolve/filename.h"
#include "mxkit/resolve/loader.h"

using namespace mxkit;
namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------------------------------------
// Expected failures, each with its cause.

enum Check : unsigned {
    kCompiles = 1,  // a lint-clean document's target compiles
    kFlattens = 2,  // the target evaluates the same after mxflatten
    kBakes = 4,     // the target (of any document) evaluates and bakes, texels = mxeval
    kRoundTrips = 8,  // a material's default bake reads back through its baked document
};

struct ExpectedFailure {
    const char* document;  // below resources/Materials
    const char* element;   // a target ("M", "graph/out", "node"; "node" covers each "node.output"), or "*": all
    unsigned checks;       // which checks it fails
    const char* reason;
};

// What MaterialX 1.39.6 does with each, from its validator and GLSL texture baker (TextureBakerGlsl, run on
// every listed document and on probes wiring a listed output to a shader input through an <output>).
const char* const kLama =
    "the material's shader takes a closure (BSDF/EDF) from Lama nodes: closures are not data, so there is no image to "
    "bake. MaterialX's baker cannot either: it bakes no image and keeps <input type=\"BSDF\" nodename=\"LamaConductor\"> "
    "without the node, a baked document its own validator rejects (\"Invalid port connection\")";
const char* const kClipped =
    "an 8-bit PNG (mxbake's default) holds 0..1: a negative value (a displacement, an emission below 0) is "
    "refused (bake/range), and bakes to EXR. MaterialX's baker cannot either: it bakes nothing of this material "
    "(a displacement shader, or an input wired by nodename= to a node without <output>, is not baked), and wired "
    "through an <output> its 8-bit image clips the value silently";
const char* const kNoInteger =
    "a varying integer cannot be stored in an image. MaterialX's baker cannot either: it captures colour images only, "
    "and folds an integer or boolean input to value=\"\" (it has no value string for them), which its own validator "
    "rejects (\"Invalid value\")";
const char* const kFlakeId =
    "a varying integer cannot be stored in an image. MaterialX's baker cannot either: the ids clip to 1 in its 8-bit "
    "capture and fold to value=\"\" (\"Invalid value\"); it fails on this document's own material (\"Given output "
    "'flakenormal' has no interface valid for shader generation\"), which mxkit bakes";

const std::vector<ExpectedFailure>& expectedFailures() {
    static const std::vector<ExpectedFailure> list{
        {"TestSuite/pbrlib/surfaceshader/lama/lama_generalized_schlick.mtlx", "*", kCompiles | kBakes, kLama},
        {"TestSuite/pbrlib/surfaceshader/lama/lama_iridescence.mtlx", "*", kCompiles | kBakes, kLama},
        {"TestSuite/pbrlib/surfaceshader/lama/lama_add.mtlx", "*", kCompiles | kBakes, kLama},
        {"TestSuite/pbrlib/surfaceshader/lama/lama_conductor.mtlx", "*", kCompiles | kBakes, kLama},
        {"TestSuite/pbrlib/surfaceshader/lama/lama_dielectric.mtlx", "*", kCompiles | kBakes, kLama},
        {"TestSuite/pbrlib/surfaceshader/lama/lama_diffuse.mtlx", "*", kCompiles | kBakes, kLama},
        {"TestSuite/pbrlib/surfaceshader/lama/lama_emission.mtlx", "*", kCompiles | kBakes, kLama},
        {"TestSuite/pbrlib/surfaceshader/lama/lama_layer.mtlx", "*", kCompiles | kBakes, kLama},
        {"TestSuite/pbrlib/surfaceshader/lama/lama_mix.mtlx", "*", kCompiles | kBakes, kLama},
        {"TestSuite/pbrlib/surfaceshader/lama/lama_sheen.mtlx", "*", kCompiles | kBakes, kLama},
        {"TestSuite/pbrlib/surfaceshader/lama/lama_sss.mtlx", "*", kCompiles | kBakes, kLama},
        {"TestSuite/pbrlib/surfaceshader/lama/lama_translucent.mtlx", "*", kCompiles | kBakes, kLama},

        {"TestSuite/stdlib/geometric/geompropvalue.mtlx", "geompropvalue_integer", kBakes, kNoInteger},
        {"TestSuite/stdlib/geometric/geompropvalue.mtlx", "geompropvalue_boolean", kBakes, kNoInteger},
        {"TestSuite/stdlib/upgrade/syntax_1_36.mtlx", "srfidval1", kBakes,
         "a varying integer cannot be stored in an image. MaterialX cannot bake it either: its own 1.36 upgrade "
         "writes geomprop as an attribute of <geompropvalue>, which its GLSL generator rejects (\"No 'geomprop' "
         "parameter found on geompropvalue node 'srfidval1'\")"},
        {"TestSuite/pbrlib/surfaceshader/flake_surfaceshader.mtlx", "flake3d.id", kBakes, kFlakeId},
        {"TestSuite/stdlib/procedural/flake.mtlx", "flake2d.id", kBakes, kFlakeId},
        {"TestSuite/stdlib/procedural/flake.mtlx", "flake3d.id", kBakes, kFlakeId},

        {"TestSuite/pbrlib/displacement/displaced_material.mtlx", "*", kRoundTrips, kClipped},
        {"TestSuite/stdlib/definition/definition_with_enum_interface.mtlx", "Mtl", kRoundTrips, kClipped},
    };
    return list;
}

// ---------------------------------------------------------------------------------------------------------

// Values are compared within 1e-5 relative (absolute below 1), NaN equal to NaN. The same kernels run on
// the same inputs either way, so only the order of float operations may differ (a subgraph folded at
// compile time instead of run per point, another batch lane, FMA contraction): a few ulps. Anything a real
// disagreement produces (an unconverted colour, a lost fileprefix reading the default texture, a wrong
// default) is orders of magnitude larger.
constexpr float kTolerance = 1e-5f;

bool close(float a, float b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    if (std::isinf(a) || std::isinf(b)) return a == b;
    return std::fabs(a - b) <= kTolerance * std::max(1.0f, std::fabs(a));
}

bool same(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (!close(a[k], b[k])) return false;
    return true;
}

std::string show(const std::vector<float>& v) {
    std::string s;
    for (float f : v) s += (s.empty() ? "" : ", ") + std::to_string(f);
    return "(" + s + ")";
}

// The points every output is compared at: the plane mxeval assumes, and two points off it with their own
// position and a tilted normal, so geometric nodes are exercised too.
const std::vector<eval::EvalPoint>& fixedPoints() {
    static const std::vector<eval::EvalPoint> points = [] {
        std::vector<eval::EvalPoint> p(3);
        p[0].uv = {0.3f, 0.7f};
        p[1].uv = {0.83f, 0.21f};
        p[1].position = std::array<float, 3>{0.4f, -1.2f, 0.65f};
        p[1].normal = {0.3f, 0.4f, 0.8660254f};
        p[2].uv = {0.05f, 0.95f};
        p[2].position = std::array<float, 3>{-2.5f, 0.75f, 1.5f};
        p[2].normal = {0.0f, 0.6f, 0.8f};
        return p;
    }();
    return points;
}

enum class Kind { Material, GraphOutput, Output, Node };

const char* kindName(Kind k) {
    switch (k) {
        case Kind::Material: return "material";
        case Kind::GraphOutput: return "nodegraph output";
        case Kind::Output: return "output";
        case Kind::Node: return "node";
    }
    return "";
}

struct Target {
    Kind kind;
    std::string path;  // as mxeval/mxbake name it: "M", "graph/out", "out", "node"
    std::string type;
    std::string output;  // one output of a multi-output node; empty otherwise
    std::string name() const { return output.empty() ? path : path + "." + output; }
};

bool isData(std::string_view type) { return eval::registerComponents(type) > 0; }

// Materials, outputs of top-level nodegraphs that implement no nodedef (those run through their nodes'
// instances), top-level outputs, and top-level nodes, each of a data type (each data-typed output of a
// multi-output node, as its nodedef declares them).
std::vector<Target> targetsOf(const Document& doc, const LibrarySet& libraries) {
    eval::LibraryLookup lookup(doc, libraries);
    std::vector<Target> targets;
    for (const Element* top : doc.root.childElements()) {
        std::string name(top->name());
        if (top->type() == "material") {
            targets.push_back({Kind::Material, name, "material", ""});
        } else if (top->is("nodegraph")) {
            if (top->hasAttribute("nodedef")) continue;
            for (const Element* out : top->childElements("output"))
                if (isData(out->type()))
                    targets.push_back({Kind::GraphOutput, name + "/" + std::string(out->name()), std::string(out->type()), ""});
        } else if (top->is("output")) {
            if (isData(top->type())) targets.push_back({Kind::Output, name, std::string(top->type()), ""});
        } else if (lint::spec::isNode(*top) && isData(top->type())) {
            targets.push_back({Kind::Node, name, std::string(top->type()), ""});
        } else if (lint::spec::isNode(*top) && top->type() == "multioutput") {
            std::string why;
            if (const Element* nodedef = lookup.nodedefFor(*top, why))
                for (const Element* out : nodedef->childElements("output"))
                    if (isData(out->type()))
                        targets.push_back({Kind::Node, name, std::string(out->type()), std::string(out->name())});
        }
    }
    return targets;
}

std::string errorsOf(const Diagnostics& diagnostics) {
    std::string out;
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Severity::Error) out += (out.empty() ? "" : " | ") + formatDiagnostic(d);
    return out.empty() ? "no error reported" : out;
}

// What the tools share: the embedded libraries and the search path, set up as mxeval and mxbake do.
struct Setup {
    fs::path materials = corpusRoot() / "materialx" / "resources" / "Materials";
    SearchPath searchPath;
    LibrarySet libraries;
    fs::path scratch;

    Setup() {
        searchPath.addPath(corpusRoot() / "materialx");
        LibraryRootOptions rootOptions;
        for (const fs::path& root : libraryRoots(rootOptions)) searchPath.addLibraryRoot(root);
        LibraryOptions libraryOptions;
        libraryOptions.searchPath = searchPath;
        libraries = loadLibraries(rootOptions, libraryOptions);
        scratch = fs::temp_directory_path() / ("mxkit_agreement_" + std::to_string(::getpid()));
        fs::create_directories(scratch);
    }
    ~Setup() {
        std::error_code ec;
        fs::remove_all(scratch, ec);
    }
};

Setup& setup() {
    static Setup s;
    return s;
}

// mxlint's xml/ and spec/ errors in a file, with the embedded libraries and the same search path; empty when
// there are none.
std::string lintErrors(const fs::path& file) {
    static lint::Linter linter = [] {
        lint::LintOptions options;
        options.useConfig = false;
        options.environmentSearchPath = false;
        options.paths = {corpusRoot() / "materialx"};
        return lint::Linter(options);
    }();
    std::string errors;
    for (const lint::Finding& f : linter.lintFile(file).findings) {
        const std::string& code = f.diagnostic.code;
        if (f.diagnostic.severity == Severity::Error && (code.rfind("xml/", 0) == 0 || code.rfind("spec/", 0) == 0))
            errors += (errors.empty() ? "" : " | ") + formatDiagnostic(f.diagnostic);
    }
    return errors;
}

eval::CompileResult compileTarget(const Document& doc, const Target& target) {
    eval::LibraryLookup lookup(doc, setup().libraries);
    eval::CompileOptions options;
    options.searchPath = &setup().searchPath;
    return eval::compile(doc, target.path, target.output, lookup, options);
}

// A material bake (8x8, one thread; float EXR unless `format` says otherwise) into a folder of its own;
// mxbake compiles each connected shader input the same way.
bake::BakeResult bakeMaterial(const Document& doc, const std::string& material, const fs::path& folder,
                              std::optional<bake::ImageFormat> format = bake::ImageFormat::Exr) {
    bake::BakeOptions options;
    options.element = material;
    options.output = folder;
    options.width = options.height = 8;
    options.format = format;
    if (format == bake::ImageFormat::Exr) options.depth = bake::BitDepth::Float;
    options.threads = 1;
    options.allowMissing = true;  // the corpus holds no images: the bake takes the defaults mxeval gives
    options.searchPath = &setup().searchPath;
    return bake::bake(doc, setup().libraries, options);
}

// One failure: the document, the element (or "*" for the document as a whole) and why.
struct Outcome {
    std::string document, element, why;
};

// Whether an entry covers a failure: the same document, and its element, the node of a "node.output", or "*".
bool covers(const ExpectedFailure& e, const Outcome& f) {
    if (f.document != e.document) return false;
    std::string_view element = e.element;
    return element == "*" || element == f.element || element == f.element.substr(0, f.element.find('.'));
}

// Compares the failures of one check with the expected ones: every unexpected failure and every entry that no
// longer fails is a failed check.
void judge(const std::vector<Outcome>& failures, Check check, const std::string& what) {
    std::vector<const ExpectedFailure*> expected;
    for (const ExpectedFailure& e : expectedFailures())
        if (e.checks & check) expected.push_back(&e);
    std::set<const ExpectedFailure*> used;
    std::size_t unexpected = 0;
    for (const Outcome& f : failures) {
        auto entry = std::find_if(expected.begin(), expected.end(), [&](const ExpectedFailure* e) { return covers(*e, f); });
        if (entry != expected.end()) {
            used.insert(*entry);
        } else {
            ++unexpected;
            FAIL_CHECK(what << ": " << f.document << " " << f.element << ": " << f.why);
        }
    }
    for (const ExpectedFailure* e : expected)
        if (!used.count(e))
            FAIL_CHECK(what << ": " << std::string(e->document) << " " << std::string(e->element) << " is listed as failing ("
                            << std::string(e->reason) << ") but passes now: remove it from the list");
    MESSAGE(what << ": " << failures.size() << " failures, " << failures.size() - unexpected << " of them expected");
}

// ---------------------------------------------------------------------------------------------------------
// The checks, one document at a time: each appends its failures and counts to its tally. The sweep runs them
// all while the document and its compiled programs are in memory (programs hold their decoded images, so
// keeping every document's would take gigabytes), and the test cases judge the tallies.

struct Compiled {
    Target target;
    std::optional<eval::Program> program;  // none for materials (baked instead) and failures
    std::string why;                        // why it failed; empty when it compiled
    std::vector<bake::BakedOutput> baked;   // a material's float EXR bake
};

struct DocumentSweep {
    fs::path file;
    std::string name;  // below resources/Materials
    bool lintClean = true;
    std::optional<Document> document;
    std::string loadErrors;
    std::vector<Compiled> targets;
};

struct Tally {
    std::vector<Outcome> failures;
    std::size_t checked = 0;  // what passed: outputs, flattenings, images (each case's message says which)
    std::size_t other = 0;    // a second count the case's message names
};

fs::path scratchPath(const std::string& stem) {
    static std::size_t next = 0;
    return setup().scratch / (stem + std::to_string(next++));
}

// The texels of an 8x8 bake of one UDIM tile (0 when the bake has none), for samplePoint.
bake::RenderRequest texelGrid(int udim) {
    bake::RenderRequest request;
    request.grid = {8, 8};
    if (udim) {
        request.udimU = (udim - 1001) % 10;
        request.udimV = (udim - 1001) / 10;
    }
    return request;
}

std::string failureOf(const Compiled& c) { return std::string(kindName(c.target.kind)) + ": " + c.why; }

// Lint clean => compiles. `checked`: targets compiled; `other`: lint-clean documents.
void checkCompiles(const DocumentSweep& d, Tally& t) {
    if (!d.lintClean) return;
    ++t.other;
    if (!d.document) t.failures.push_back({d.name, "*", "lints clean but does not load: " + d.loadErrors});
    for (const Compiled& c : d.targets) {
        if (c.why.empty()) ++t.checked;
        else t.failures.push_back({d.name, c.target.name(), failureOf(c)});
    }
}

// Flattening keeps values. `checked`: output flattenings compared; `other`: custom node instances replaced.
void checkFlattening(const DocumentSweep& d, Tally& t) {
    // A document is flattened when there is something to compare: an evaluable output, or a clean lint.
    bool any = d.lintClean;
    for (const Compiled& c : d.targets) any = any || c.program;
    if (!any) return;
    for (bool graphs : {false, true}) {
        const std::string mode = graphs ? " (--flatten-graphs)" : "";
        FlattenOptions options;
        options.flattenGraphs = graphs;
        FlattenResult r = flattenDocument(d.file, setup().searchPath, setup().libraries, options);
        if (!r.document) {
            t.failures.push_back({d.name, "*", "does not flatten" + mode + ": " + errorsOf(r.diagnostics)});
            continue;
        }
        fs::path out = scratchPath("flat").replace_extension(".mtlx");
        if (std::optional<Diagnostic> failed = writeFlattened(std::move(*r.document), out, PathStyle::Relative)) {
            t.failures.push_back({d.name, "*", "flattened" + mode + " but not written: " + formatDiagnostic(*failed)});
            continue;
        }
        if (d.lintClean)
            if (std::string errors = lintErrors(out); !errors.empty())
                t.failures.push_back({d.name, "*", "lints clean, but not once flattened" + mode + ": " + errors});
        LoadResult back = loadDocument(out, setup().searchPath);
        if (!back.document || hasErrors(back.diagnostics)) {
            t.failures.push_back({d.name, "*", "flattened" + mode + " but does not load: " + errorsOf(back.diagnostics)});
            continue;
        }
        for (const Compiled& c : d.targets) {
            if (!c.program) continue;
            // --flatten-graphs replaces an instance of a custom node by its graph's nodes: the node is gone,
            // what was connected to it is rewired (and compared through those outputs).
            if (graphs && c.target.kind == Kind::Node && !back.document->root.findChild(c.target.path)) {
                ++t.other;
                continue;
            }
            eval::CompileResult after = compileTarget(*back.document, c.target);
            if (!after.program) {
                t.failures.push_back({d.name, c.target.name(), "no longer compiles" + mode + ": " + errorsOf(after.diagnostics)});
                continue;
            }
            std::string differs;
            for (const eval::EvalPoint& p : fixedPoints()) {
                // One output per target: a graph output, a node's single output, or the one named.
                auto a = eval::evaluateAt(*c.program, p).at(0), b = eval::evaluateAt(*after.program, p).at(0);
                if (!same(a, b) && differs.empty())
                    differs = "at uv (" + std::to_string(p.uv[0]) + ", " + std::to_string(p.uv[1]) + ") " + show(a) +
                              " before, " + show(b) + " after";
            }
            if (differs.empty()) {
                ++t.checked;
                continue;
            }
            for (const Diagnostic& diagnostic : after.diagnostics)
                if (diagnostic.severity != Severity::Note) differs += " | after: " + formatDiagnostic(diagnostic);
            t.failures.push_back({d.name, c.target.name(), "evaluates differently after flattening" + mode + ": " + differs});
        }
    }
}

// Evaluates and bakes, texels = mxeval. `checked`: outputs baked as mxeval gives them; `other`: materials.
void checkBakes(const DocumentSweep& d, Tally& t) {
    if (!d.document) {
        t.failures.push_back({d.name, "*", "does not load: " + d.loadErrors});
        return;
    }
    for (const Compiled& c : d.targets) {
        if (!c.why.empty()) {
            t.failures.push_back({d.name, c.target.name(), failureOf(c)});
            continue;
        }
        if (c.target.kind == Kind::Material) {
            ++t.other;
            continue;
        }
        // Image types bake to an image even when uniform; the others (integer, boolean, matrices) can only
        // fold to a constant.
        const bool image = c.target.type.rfind("float", 0) == 0 || c.target.type.rfind("color", 0) == 0 ||
                           c.target.type.rfind("vector", 0) == 0;
        bake::BakeOptions options;
        options.element = c.target.path;
        options.elementOutput = c.target.output;
        // <UDIM> in the name: a document with a udimset bakes one image per tile.
        options.output = scratchPath("out").replace_extension(".<UDIM>.exr");
        options.width = options.height = 8;
        options.depth = bake::BitDepth::Float;
        options.threads = 1;
        options.foldConstants = !image;
        options.allowMissing = true;  // the corpus holds no images: the bake takes the defaults mxeval gives
        options.searchPath = &setup().searchPath;
        bake::BakeResult r = bake::bake(*d.document, setup().libraries, options);
        if (r.status != bake::BakeResult::Status::Ok || r.outputs.empty()) {
            t.failures.push_back({d.name, c.target.name(), "does not bake: " + errorsOf(r.diagnostics)});
            continue;
        }
        std::string differs;
        for (const bake::BakedOutput& o : r.outputs) {
            if (o.folded) {
                const std::vector<float> want = eval::evaluateAt(*c.program, eval::EvalPoint{}).at(0);
                ValueResult v = parseValue(o.type, o.value);
                std::vector<float> value = v ? v.value->floats : std::vector<float>{};
                if (v && value.empty())
                    for (int i : v.value->integers) value.push_back(static_cast<float>(i));
                if (!same(value, want) && differs.empty()) differs = "folds to " + o.value + ", mxeval gives " + show(want);
                continue;
            }
            image::ReadResult read = image::readImage(o.path);
            if (!read.image) {
                if (differs.empty()) differs = "baked image unreadable: " + read.error;
                continue;
            }
            const bake::RenderRequest grid = texelGrid(o.udim);
            for (auto [x, y] : {std::pair{0, 0}, {7, 0}, {3, 4}, {0, 7}, {7, 7}}) {
                const eval::EvalPoint p = bake::texelPoint(grid, x, y);  // as the bake evaluates the texel
                std::vector<float> want = eval::evaluateAt(*c.program, p).at(0);
                std::vector<float> got;
                for (int k = 0; k < read.image->channels; ++k) got.push_back(read.image->at(x, y, k));
                if (!same(got, want) && differs.empty())
                    differs = o.path.filename().string() + " texel (" + std::to_string(x) + ", " + std::to_string(y) +
                              ") holds " + show(got) + ", mxeval at uv (" + std::to_string(p.uv[0]) + ", " +
                              std::to_string(p.uv[1]) + ") gives " + show(want);
            }
        }
        if (differs.empty()) ++t.checked;
        else t.failures.push_back({d.name, c.target.name(), differs});
    }
}

// The default bake reads back. The float EXR bake of the sweep holds mxeval's values (checkBakes compares the
// graphs behind them); the default bake's document, evaluated with mxeval at every texel centre, must give
// them back within 8-bit quantization: half a step is 0.002 for data, at most 0.0045 for sRGB-encoded colour
// in [0, 1]. `checked`: images read back; `other`: materials baked with the defaults.
void checkRoundTrip(const DocumentSweep& d, Tally& t) {
    constexpr float kQuantization = 0.005f;
    for (const Compiled& c : d.targets) {
        if (c.target.kind != Kind::Material || !c.why.empty()) continue;
        bake::BakeResult r = bakeMaterial(*d.document, c.target.path, scratchPath("png"), std::nullopt);
        if (r.status != bake::BakeResult::Status::Ok || !r.document) {
            t.failures.push_back({d.name, c.target.name(), "bakes to EXR but not with the defaults: " + errorsOf(r.diagnostics)});
            continue;
        }
        if (std::string errors = lintErrors(*r.document); !errors.empty())
            t.failures.push_back({d.name, c.target.name(), "its baked document does not lint clean: " + errors});
        LoadResult baked = loadDocument(*r.document, setup().searchPath);
        if (!baked.document || hasErrors(baked.diagnostics)) {
            t.failures.push_back({d.name, c.target.name(), "its baked document does not load: " + errorsOf(baked.diagnostics)});
            continue;
        }
        ++t.other;
        std::string differs;
        for (const bake::BakedOutput& o : r.outputs) {
            if (o.folded) continue;
            auto exr = std::find_if(c.baked.begin(), c.baked.end(), [&](const bake::BakedOutput& e) {
                return e.input == o.input && e.material == o.material && e.udim == o.udim;
            });
            if (exr == c.baked.end() || exr->folded) {
                differs = o.input + ": baked to an image with the defaults, but not to EXR";
                break;
            }
            // The baked document's image node reading this file (its name with the tile substituted).
            const Element* reader = nullptr;
            for (const Element* node : baked.document->root.childElements("image"))
                for (const Element* in : node->childElements("input")) {
                    SubstitutionContext tile;
                    if (o.udim) tile.udim = o.udim;
                    if (in->name() == "file" && substituteFilename(in->attribute("value"), tile).text == o.path.filename().string())
                        reader = node;
                }
            image::ReadResult want = image::readImage(exr->path);
            if (!reader || !want.image) {
                differs = o.input + ": " + (reader ? "the EXR bake is unreadable" : "no image node of the baked document reads " + o.path.filename().string());
                break;
            }
            Target node{Kind::Node, std::string(reader->name()), std::string(reader->type()), ""};
            eval::CompileResult compiled = compileTarget(*baked.document, node);
            if (!compiled.program) {
                differs = o.input + ": the baked document's " + node.path + " does not compile: " + errorsOf(compiled.diagnostics);
                break;
            }
            const bake::RenderRequest grid = texelGrid(o.udim);
            for (int texel = 0; texel < 64; ++texel) {
                const int x = texel % 8, y = texel / 8;
                const eval::EvalPoint p = bake::texelPoint(grid, x, y);  // as the bake evaluates the texel
                std::vector<float> got = eval::evaluateAt(*compiled.program, p).at(0), expected;
                for (int k = 0; k < want.image->channels; ++k) expected.push_back(want.image->at(x, y, k));
                bool near = got.size() == expected.size();
                for (std::size_t k = 0; near && k < got.size(); ++k) near = std::fabs(got[k] - expected[k]) <= kQuantization;
                if (!near && differs.empty())
                    differs = o.input + " (" + o.path.filename().string() + ") reads back " + show(got) + " at texel (" +
                              std::to_string(x) + ", " + std::to_string(y) + "), baked as " + show(expected);
            }
            ++t.checked;
        }
        if (!differs.empty()) t.failures.push_back({d.name, c.target.name(), differs});
    }
}

// The project's own documents for the sweep: shapes MaterialX's test suite has no document of (a nodegraph
// nested in another), each found to disagree between the tools once.
std::vector<fs::path> ownDocuments() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(fs::path(MXKIT_SOURCE_DIR) / "tests" / "data" / "agreement"))
        if (entry.is_regular_file() && entry.path().extension() == ".mtlx") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

struct Sweep {
    std::size_t documents = 0;
    Tally compiles, flattens, bakes, roundTrips;
    double seconds = 0.0;
};

// Every document read, linted, its targets compiled (materials baked to EXR) once, then checked.
const Sweep& sweep() {
    static const Sweep s = [] {
        auto start = std::chrono::steady_clock::now();
        Sweep out;
        // MaterialX's documents, then the project's own of shapes they lack (tests/data/agreement).
        std::vector<fs::path> files = corpusDocuments("materialx/resources/Materials");
        for (const fs::path& file : ownDocuments()) files.push_back(file);
        for (const fs::path& file : files) {
            ++out.documents;
            DocumentSweep d;
            d.file = file;
            d.name = file.lexically_relative(setup().materials).generic_string();
            if (d.name.rfind("..", 0) == 0) d.name = file.lexically_relative(MXKIT_SOURCE_DIR).generic_string();
            d.lintClean = lintErrors(file).empty();
            LoadResult loaded = loadDocument(file, setup().searchPath);
            if (!loaded.document || hasErrors(loaded.diagnostics)) {
                d.loadErrors = errorsOf(loaded.diagnostics);
            } else {
                d.document = std::move(loaded.document);
                for (const Target& t : targetsOf(*d.document, setup().libraries)) {
                    Compiled c{t, std::nullopt, {}, {}};
                    if (t.kind == Kind::Material) {
                        bake::BakeResult r = bakeMaterial(*d.document, t.path, scratchPath("exr"));
                        if (r.status != bake::BakeResult::Status::Ok) c.why = errorsOf(r.diagnostics);
                        else c.baked = std::move(r.outputs);
                    } else {
                        eval::CompileResult r = compileTarget(*d.document, t);
                        if (r.program) c.program = std::move(r.program);
                        else c.why = errorsOf(r.diagnostics);
                    }
                    d.targets.push_back(std::move(c));
                }
            }
            checkCompiles(d, out.compiles);
            checkFlattening(d, out.flattens);
            checkBakes(d, out.bakes);
            checkRoundTrip(d, out.roundTrips);
        }
        out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return out;
    }();
    return s;
}

}  // namespace

TEST_CASE("agreement: a document mxlint finds no xml/ or spec/ error in compiles every material and data-typed output") {
    const Sweep& s = sweep();
    MESSAGE(s.documents << " documents (the sweep of all four checks took " << s.seconds << " s), " << s.compiles.other
                        << " lint clean; " << s.compiles.checked << " of their materials and outputs compile");
    CHECK(s.documents > 100);
    judge(s.compiles.failures, kCompiles, "lint clean => compiles");
}

TEST_CASE("agreement: every evaluable output gives the same values after mxflatten, with and without --flatten-graphs") {
    const Sweep& s = sweep();
    MESSAGE(s.flattens.checked << " output flattenings evaluate the same at " << fixedPoints().size() << " points; "
                               << s.flattens.other << " top-level custom node instances replaced by their graphs");
    CHECK(s.flattens.checked > 200);
    judge(s.flattens.failures, kFlattens, "flatten keeps values");
}

TEST_CASE("agreement: every material and data-typed output evaluates and bakes, the texel centres as mxeval gives") {
    const Sweep& s = sweep();
    MESSAGE(s.bakes.other << " materials baked; " << s.bakes.checked
                          << " outputs baked as mxeval gives them (images at 5 texel centres, or folded constants)");
    CHECK(s.bakes.other > 30);
    judge(s.bakes.failures, kBakes, "evaluates and bakes");
}

TEST_CASE("agreement: a material baked with mxbake's defaults (8-bit PNG) lints clean and reads back through its baked document") {
    const Sweep& s = sweep();
    MESSAGE(s.roundTrips.other << " materials baked with the defaults; " << s.roundTrips.checked
                               << " of their images read back through the baked document");
    CHECK(s.roundTrips.other > 30);
    judge(s.roundTrips.failures, kRoundTrips, "baked document reads back");
}
