#include "mxkit/eval.h"

#include "mxkit/api_error.h"
#include "mxkit/bake/tile_renderer.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/eval/overrides.h"
#include "mxkit/eval/transform.h"
#include "mxkit/model/value.h"
#include "mxkit/resolve/loader.h"

namespace mxkit {
namespace {

// The value in the document's syntax, typed as the output is.
std::string formatComponents(const std::string& type, const std::vector<float>& components) {
    Value v;
    v.typeName = type;
    std::optional<TypeKind> kind = builtinType(type);
    v.kind = kind ? *kind : TypeKind::Float;
    if (v.kind == TypeKind::Integer || v.kind == TypeKind::Boolean) {
        for (float f : components) v.integers.push_back(static_cast<int>(f));
    } else {
        v.floats = components;
    }
    return formatValue(v);
}

}  // namespace

std::optional<Diagnostic> checkEvalSettings(const EvalSettings& settings) {
    for (const std::string& text : settings.overrides)
        if (!eval::parseInputOverride(text))
            return apiError("eval/settings", "--set takes NODE.INPUT=VALUE, not '" + text + "'");
    if (settings.resolution[0] <= 0 || settings.resolution[1] <= 0)
        return apiError("eval/settings", "the resolution " + std::to_string(settings.resolution[0]) + "x" +
                                             std::to_string(settings.resolution[1]) + " is not positive");
    if (settings.transform) {
        eval::SpaceTransformResult made = eval::makeSpaceTransform(*settings.transform);
        if (!made.transform) return apiError("eval/settings", "--transform: " + made.error);
    }
    return std::nullopt;
}

Evaluation evaluate(const std::filesystem::path& file, std::string_view element, const EvalSettings& settings,
                    const Libraries& libraries) {
    Evaluation result;
    if (std::optional<Diagnostic> refused = checkEvalSettings(settings)) {
        result.diagnostics.push_back(std::move(*refused));
        return result;
    }
    std::vector<eval::InputOverride> overrides;
    for (const std::string& text : settings.overrides) overrides.push_back(*eval::parseInputOverride(text));
    const SearchPath& searchPath = libraries.searchPath();
    LoadResult loaded = loadDocument(file, searchPath);
    result.diagnostics = std::move(loaded.diagnostics);
    if (!loaded.document || hasErrors(result.diagnostics)) return result;
    Document& doc = *loaded.document;
    eval::LibraryLookup definitions(doc, libraries.set());
    for (const eval::InputOverride& o : overrides) {
        if (std::optional<Diagnostic> problem = eval::applyInputOverride(doc, o, definitions)) {
            result.diagnostics.push_back(std::move(*problem));
            return result;
        }
    }
    eval::CompileOptions options;
    options.searchPath = &searchPath;
    eval::CompileResult compiled = eval::compile(doc, element, settings.output, definitions, options);
    result.diagnostics.insert(result.diagnostics.end(), compiled.diagnostics.begin(), compiled.diagnostics.end());
    if (!compiled.program) return result;

    eval::EvalPoint point;
    point.uv = settings.uv;
    const bake::BakeGeometry surface =
        settings.geometry == Geometry::BakeQuad ? bake::BakeGeometry::Quad : bake::BakeGeometry::Uv;
    point.position = settings.position ? *settings.position : bake::bakePosition(surface, settings.uv[0], settings.uv[1], 0, 0);
    point.dPdu = {bake::bakePositionPerUv(surface), 0.0f, 0.0f};
    point.dPdv = {0.0f, bake::bakePositionPerUv(surface), 0.0f};
    point.normal = settings.normal;
    point.frame = settings.frame;
    point.time = settings.time;
    point.resolution = settings.resolution;
    point.footprint = settings.footprint;
    std::optional<eval::SpaceTransform> toWorld;
    if (settings.transform) {
        toWorld = eval::makeSpaceTransform(*settings.transform).transform;  // checkEvalSettings made sure it is one
        point.toWorld = &*toWorld;
    }
    std::vector<std::vector<float>> values = eval::evaluateAt(*compiled.program, point);
    const auto& outs = compiled.program->outputs;
    for (std::size_t i = 0; i < outs.size(); ++i)
        result.outputs.push_back({outs[i].name, outs[i].type, values[i], formatComponents(outs[i].type, values[i])});
    result.instructions = compiled.program->instructions.size();
    result.registers = compiled.program->registers.size();
    result.constant = !compiled.program->readsGeometry;
    result.ok = true;
    return result;
}

}  // namespace mxkit
