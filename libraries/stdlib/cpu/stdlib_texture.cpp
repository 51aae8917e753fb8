// Kernels of the stdlib image nodes: image, latlongimage, hextiledimage and hextilednormalmap. prepare()
// opens the file once as an eval::Texture (in OpenImageIO's texture cache); the kernels sample it per lane,
// over the lane's footprint when the points are texels of a bake: each kernel differentiates the input its
// texture coordinate comes from (KernelDefinition::differentiatedInput). tiledimage and triplanarprojection are nodegraphs over <image> and need no kernel of their own.
// Numerics follow the official GLSL implementations; docs/evaluator-textures.md lists every choice.

#include <algorithm>
#include <cmath>
#include <memory>

#include "mxkit/eval/colorspace.h"
#include "mxkit/eval/kernel.h"
#include "mxkit/eval/texture.h"

namespace mxkit::stdlib_cpu {
namespace {

using eval::AddressMode;
using eval::FilterType;
using eval::InPort;
using eval::KernelCall;
using eval::OutPort;
using eval::PrepareContext;
using eval::SamplerSettings;
using eval::TexcoordFootprint;
using eval::Texture;

struct TextureState {
    Texture texture;
    SamplerSettings sampler;
};

void warn(const PrepareContext& context, std::string message) {
    if (context.diagnostics)
        context.diagnostics->push_back(
            Diagnostic{Severity::Warning, "eval/image", std::move(message), context.location, {}});
}

bool isColorType(const PrepareContext& context) {
    return !context.outputTypes.empty() && eval::isColorManagedType(context.outputTypes[0]);
}

// Loads the `file` input; colour management applies to colour outputs only, as MaterialX's shader
// generators apply it to color3/color4 images only.
Texture loadFileInput(const PrepareContext& context, bool colorManaged) {
    const PrepareContext::Input* file = context.find("file");
    if (!file) return Texture::load("", {}, context.location, context.diagnostics);
    eval::TextureOptions options;
    if (const PrepareContext::Input* layer = context.find("layer")) options.layer = layer->text;
    if (colorManaged) {
        options.sourceColorspace = file->colorspace;
        options.targetColorspace = context.workingColorspace;
    }
    // Problems with the file are the value's: reported where it was written, not in the library's graph.
    return Texture::load(file->text, options, file->location.known() ? file->location : context.location,
                         context.diagnostics);
}

template <class Enum, class Parse>
Enum stringSetting(const PrepareContext& context, const char* name, Enum fallback, Parse parse) {
    const PrepareContext::Input* input = context.find(name);
    if (!input || input->text.empty()) return fallback;
    if (auto parsed = parse(input->text)) return *parsed;
    warn(context, std::string("unknown ") + name + " '" + input->text + "'; using the default");
    return fallback;
}

// The default value of lane i as RGBA: the port's components, the rest 0 (alpha 1).
inline void laneDefault(const InPort& port, int lane, float* rgba) {
    for (int c = 0; c < 4; ++c) rgba[c] = c < port.components ? port.at(c, lane) : (c == 3 ? 1.0f : 0.0f);
}

inline void store(const OutPort& out, int lane, const float* rgba) {
    for (int c = 0; c < out.components; ++c) out.component(c)[lane] = rgba[c];
}

// ---- image --------------------------------------------------------------------------------------------
// Inputs: file, layer, default, texcoord, uaddressmode, vaddressmode, filtertype, framerange, frameoffset,
// frameendaction.

std::shared_ptr<const void> prepareImage(const PrepareContext& context) {
    auto state = std::make_shared<TextureState>();
    state->texture = loadFileInput(context, isColorType(context));
    state->sampler.u = stringSetting(context, "uaddressmode", AddressMode::Periodic, eval::parseAddressMode);
    state->sampler.v = stringSetting(context, "vaddressmode", AddressMode::Periodic, eval::parseAddressMode);
    state->sampler.filter = stringSetting(context, "filtertype", FilterType::Linear, eval::parseFilterType);
    return state;
}

// The ports the differentiated input adds after the nodedef's `inputs` (KernelDefinition::
// differentiatedInput): 0 one texel further in u, 1 in v, 2 at the unshifted point; null where the caller
// gave none (a kernel run on its own).
inline const InPort* shiftedPort(const KernelCall& call, int inputs, int which) {
    return call.inputCount == inputs + 3 ? &call.in(inputs + which) : nullptr;
}

constexpr int kImageInputs = 10;

void mx_image(const KernelCall& call) {
    const auto& state = *static_cast<const TextureState*>(call.state);
    const InPort& fallback = call.in(2);
    const InPort& texcoord = call.in(3);
    const InPort* du = shiftedPort(call, kImageInputs, 0);
    const InPort* dv = shiftedPort(call, kImageInputs, 1);
    const InPort* base = shiftedPort(call, kImageInputs, 2);
    const OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        float d[4], rgba[4];
        laneDefault(fallback, i, d);
        const TexcoordFootprint fp = eval::texcoordFootprint(call.geometry, base ? *base : texcoord, du, dv, i);
        state.texture.sample(eval::pointUv(call.geometry, i), texcoord.at(0, i), texcoord.at(1, i), fp, state.sampler, d, rgba);
        store(out, i, rgba);
    }
}

struct V2Coord {
    float u, v;
};

// ---- latlongimage --------------------------------------------------------------------------------------
// Inputs: file, default, viewdir, rotation. The official nodegraph NG_latlongimage, as one kernel:
// u = atan2(x, z) * -1/(2 pi) + 0.5 + rotation / 360, v = asin(y) / pi + 0.5, sampled periodic in u,
// mirror in v, linear.

std::shared_ptr<const void> prepareLatlong(const PrepareContext& context) {
    auto state = std::make_shared<TextureState>();
    state->texture = loadFileInput(context, true);
    state->sampler = {AddressMode::Periodic, AddressMode::Mirror, FilterType::Linear};
    return state;
}

inline V2Coord latlongCoord(const InPort& dir, float rotation, int i) {
    const float x = dir.at(0, i), y = dir.at(1, i), z = dir.at(2, i);
    const float longitude = std::atan2(x, z) * -0.15915494f + 0.5f;
    return {rotation * 0.00277778f + longitude, std::asin(std::clamp(y, -1.0f, 1.0f)) * 0.31830989f + 0.5f};
}

// The change of the latlong coordinate towards a neighbour's; across the seam where u wraps, the short
// way round (a GPU's derivatives take the long way, and blur a line along the seam).
inline V2Coord latlongDelta(V2Coord from, V2Coord to) {
    float du = to.u - from.u;
    du -= std::round(du);
    return {du, to.v - from.v};
}

constexpr int kLatlongInputs = 4;

void mx_latlongimage(const KernelCall& call) {
    const auto& state = *static_cast<const TextureState*>(call.state);
    const InPort& fallback = call.in(1);
    const InPort& dir = call.in(2);
    const InPort& rotation = call.in(3);
    const InPort* dirU = shiftedPort(call, kLatlongInputs, 0);
    const InPort* dirV = shiftedPort(call, kLatlongInputs, 1);
    const InPort* dirBase = shiftedPort(call, kLatlongInputs, 2);
    const bool footprint = call.geometry && call.geometry->footprint && dirU && dirV && dirBase;
    const OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        const V2Coord uv = latlongCoord(dir, rotation.at(0, i), i);
        TexcoordFootprint fp;
        if (footprint) {
            const V2Coord at = latlongCoord(*dirBase, rotation.at(0, i), i);
            const V2Coord x = latlongDelta(at, latlongCoord(*dirU, rotation.at(0, i), i));
            const V2Coord y = latlongDelta(at, latlongCoord(*dirV, rotation.at(0, i), i));
            fp = {x.u, x.v, y.u, y.v};
        }
        float d[4], rgba[4];
        laneDefault(fallback, i, d);
        state.texture.sample(eval::pointUv(call.geometry, i), uv.u, uv.v, fp, state.sampler, d, rgba);
        store(out, i, rgba);
    }
}

// ---- hex tiling (mx_hextile.glsl) ---------------------------------------------------------------------

struct V2 {
    float x, y;
};
struct V3 {
    float x, y, z;
};

inline float fract(float x) { return x - std::floor(x); }
inline float mixf(float a, float b, float t) { return a * (1.0f - t) + b * t; }

// The shadertoy 4djSRW hash the official code uses.
inline V2 hextileHash(V2 p) {
    float p3x = fract(p.x * 0.1031f), p3y = fract(p.y * 0.1030f), p3z = fract(p.x * 0.0973f);
    const float d = p3x * (p3y + 33.33f) + p3y * (p3z + 33.33f) + p3z * (p3x + 33.33f);
    p3x += d;
    p3y += d;
    p3z += d;
    return {fract((p3x + p3y) * p3z), fract((p3x + p3z) * p3y)};
}

inline float schlickGain(float x, float r) {
    const float rr = std::clamp(r, 0.001f, 0.999f);
    const float a = (1.0f / rr - 2.0f) * (1.0f - 2.0f * x);
    return x < 0.5f ? x / (a + 1.0f) : (a - x) / (a - 1.0f);
}

inline V3 blendWeights(V3 luminance, V3 tile, float falloff) {
    V3 w{luminance.x * std::pow(tile.x, 7.0f), luminance.y * std::pow(tile.y, 7.0f), luminance.z * std::pow(tile.z, 7.0f)};
    float sum = w.x + w.y + w.z;
    w = {w.x / sum, w.y / sum, w.z / sum};
    if (falloff != 0.5f) {
        w = {schlickGain(w.x, falloff), schlickGain(w.y, falloff), schlickGain(w.z, falloff)};
        sum = w.x + w.y + w.z;
        w = {w.x / sum, w.y / sum, w.z / sum};
    }
    return w;
}

struct Hextile {
    V2 coords[3];
    V3 weights;
    float rotations[3];  // radians
    float scales[3];
};

// `coord` is in texture space (the official code's mx_transform_uv with its v flip already applied).
inline Hextile hextileCoord(V2 coord, float rotation, V2 rotationRange, float scale, V2 scaleRange, float offset,
                            V2 offsetRange) {
    const float sqrt3_2 = std::sqrt(3.0f) * 2.0f;
    const V2 st{coord.x * sqrt3_2, coord.y * sqrt3_2};
    // GLSL mat2(1, 0, -0.57735027, 1.15470054) is column-major: skewed = (x - 0.57735027 y, 1.15470054 y).
    const V2 skewed{st.x - 0.57735027f * st.y, 1.15470054f * st.y};
    const V2 frac{fract(skewed.x), fract(skewed.y)};
    const float tz = 1.0f - frac.x - frac.y;
    const float s = -tz >= 0.0f ? 1.0f : 0.0f;  // step(0, -z)
    const float s2 = 2.0f * s - 1.0f;
    Hextile h;
    h.weights = {-tz * s2, s - frac.y * s2, s - frac.x * s2};

    const int bx = static_cast<int>(std::floor(skewed.x)), by = static_cast<int>(std::floor(skewed.y));
    const int si = static_cast<int>(s);
    const int ids[3][2] = {{bx + si, by + si}, {bx + si, by + 1 - si}, {bx + 1 - si, by + si}};
    const float rrx = rotationRange.x * 0.017453292f, rry = rotationRange.y * 0.017453292f;
    for (int k = 0; k < 3; ++k) {
        const V2 id{static_cast<float>(ids[k][0]), static_cast<float>(ids[k][1])};
        // mat2(1, 0, 0.5, 1 / 1.15470054) * (id / sqrt3_2), column-major.
        const V2 q{id.x / sqrt3_2, id.y / sqrt3_2};
        const V2 ctr{q.x + 0.5f * q.y, q.y * (1.0f / 1.15470054f)};
        const V2 rand = hextileHash({id.x + 0.12345f, id.y + 0.12345f});
        const float r = mixf(rrx, rry, rand.x * rotation);
        const float sr = std::sin(r), cr = std::cos(r);
        const float sc = mixf(1.0f, mixf(scaleRange.x, scaleRange.y, rand.y), scale);
        const V2 off{mixf(offsetRange.x, offsetRange.y, rand.x * offset), mixf(offsetRange.x, offsetRange.y, rand.y * offset)};
        // (coord - ctr) * mat2(cr, -sr, sr, cr): a row vector times the matrix, i.e. dots with its columns.
        const V2 d{coord.x - ctr.x, coord.y - ctr.y};
        const V2 rotated{d.x * cr - d.y * sr, d.x * sr + d.y * cr};
        h.coords[k] = {rotated.x / sc + ctr.x + off.x, rotated.y / sc + ctr.y + off.y};
        h.rotations[k] = r;
        h.scales[k] = sc;
    }
    return h;
}

struct HextileInputs {
    eval::PointUv point;  // picks the tile of a UDIM set
    V2 coord;
    V2 ddx{0.0f, 0.0f}, ddy{0.0f, 0.0f};  // the coordinate's change to the neighbours in x and y (a bake)
    float rotation, scale, offset, falloff;
    V2 rotationRange, scaleRange, offsetRange;
};

inline V2 v2(const InPort& p, int i) { return {p.at(0, i), p.at(1, i)}; }
inline V3 v3(const InPort& p, int i) { return {p.at(0, i), p.at(1, i), p.at(2, i)}; }

// Texcoord (input 2) times tiling (input 3), v flipped, and the tiling inputs 4..10, which both hextile
// nodes share in this order. `inputs` is the node's count of inputs, after which come the texcoord's
// shifted ports.
inline HextileInputs hextileInputs(const KernelCall& call, int inputs, int i) {
    const V2 uv = v2(call.in(2), i), tiling = v2(call.in(3), i);
    HextileInputs in{eval::pointUv(call.geometry, i), {uv.x * tiling.x, 1.0f - uv.y * tiling.y}, {0.0f, 0.0f}, {0.0f, 0.0f},
                     call.in(4).at(0, i), call.in(6).at(0, i), call.in(8).at(0, i), call.in(10).at(0, i),
                     v2(call.in(5), i), v2(call.in(7), i), v2(call.in(9), i)};
    const InPort* base = shiftedPort(call, inputs, 2);
    const TexcoordFootprint fp = eval::texcoordFootprint(call.geometry, base ? *base : call.in(2),
                                                         shiftedPort(call, inputs, 0), shiftedPort(call, inputs, 1), i);
    in.ddx = {fp.dudx * tiling.x, -fp.dvdx * tiling.y};
    in.ddy = {fp.dudy * tiling.x, -fp.dvdy * tiling.y};
    return in;
}

inline Hextile hextileAt(const HextileInputs& in) {
    return hextileCoord(in.coord, in.rotation, in.rotationRange, in.scale, in.scaleRange, in.offset, in.offsetRange);
}

// The official nodes sample with the default sampler: periodic, linear, and the coordinate's derivatives
// turned and scaled as tile k turns and scales its coordinate. Texture::sample takes MaterialX texcoords
// (v up), so the texture-space t of a hextile coordinate goes back as 1 - t.
inline void sampleTile(const TextureState& state, const HextileInputs& in, const Hextile& h, int k,
                       const float* fallback, float* out) {
    const float sr = std::sin(h.rotations[k]), cr = std::cos(h.rotations[k]), sc = h.scales[k];
    const V2 dx{(in.ddx.x * cr - in.ddx.y * sr) / sc, (in.ddx.x * sr + in.ddx.y * cr) / sc};
    const V2 dy{(in.ddy.x * cr - in.ddy.y * sr) / sc, (in.ddy.x * sr + in.ddy.y * cr) / sc};
    const V2 st = h.coords[k];
    state.texture.sample(in.point, st.x, 1.0f - st.y, TexcoordFootprint{dx.x, -dx.y, dy.x, -dy.y}, state.sampler, fallback, out);
}

std::shared_ptr<const void> prepareHextile(const PrepareContext& context) {
    auto state = std::make_shared<TextureState>();
    state->texture = loadFileInput(context, isColorType(context));
    state->sampler = {AddressMode::Periodic, AddressMode::Periodic, FilterType::Linear};
    return state;
}

// ---- hextiledimage: file, default, texcoord, tiling, rotation, rotationrange, scale, scalerange, offset,
// offsetrange, falloff, falloffcontrast, lumacoeffs.

constexpr int kHextiledImageInputs = 13;
constexpr int kHextiledNormalmapInputs = 16;

void mx_hextiledimage(const KernelCall& call) {
    const auto& state = *static_cast<const TextureState*>(call.state);
    const OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        const HextileInputs in = hextileInputs(call, kHextiledImageInputs, i);
        const Hextile h = hextileAt(in);
        const float contrast = call.in(11).at(0, i);
        const V3 luma = v3(call.in(12), i);
        float d[4], c[3][4];
        laneDefault(call.in(1), i, d);
        for (int k = 0; k < 3; ++k) sampleTile(state, in, h, k, d, c[k]);
        float cw[3];
        for (int k = 0; k < 3; ++k) cw[k] = mixf(1.0f, c[k][0] * luma.x + c[k][1] * luma.y + c[k][2] * luma.z, contrast);
        const V3 w = blendWeights({cw[0], cw[1], cw[2]}, h.weights, in.falloff);
        const V3 aw = blendWeights({1.0f, 1.0f, 1.0f}, h.weights, in.falloff);
        float rgba[4];
        for (int ch = 0; ch < 3; ++ch) rgba[ch] = w.x * c[0][ch] + w.y * c[1][ch] + w.z * c[2][ch];
        rgba[3] = aw.x * c[0][3] + aw.y * c[1][3] + aw.z * c[2][3];
        store(out, i, rgba);
    }
}

// ---- hextilednormalmap: file, default, texcoord, tiling, rotation, rotationrange, scale, scalerange,
// offset, offsetrange, falloff, strength, flip_g, normal, tangent, bitangent.

inline V3 add(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 mul(V3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline float dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 normalize(V3 a) {
    const float len = std::sqrt(dot(a, a));
    return len > 0.0f ? mul(a, 1.0f / len) : a;
}

// mx_axis_rotation_matrix(a, r) times v. The GLSL mat3 constructor fills columns, so the nine values as
// written are the transpose of the row-major Rodrigues matrix; this multiplies by that transpose.
inline V3 axisRotate(V3 a, float r, V3 v) {
    const float s = std::sin(r), c = std::cos(r), omc = 1.0f - c;
    const float m[9] = {a.x * a.x * omc + c,       a.x * a.y * omc - a.z * s, a.x * a.z * omc + a.y * s,
                        a.y * a.x * omc + a.z * s, a.y * a.y * omc + c,       a.y * a.z * omc - a.x * s,
                        a.z * a.x * omc - a.y * s, a.z * a.y * omc + a.x * s, a.z * a.z * omc + c};
    return {m[0] * v.x + m[3] * v.y + m[6] * v.z, m[1] * v.x + m[4] * v.y + m[7] * v.z,
            m[2] * v.x + m[5] * v.y + m[8] * v.z};
}

inline V3 normalToGradient(V3 n, V3 np) {
    const float d = dot(n, np);
    const float denom = std::max(1e-8f, std::fabs(d));  // M_FLOAT_EPS
    return mul(add(mul(n, d), mul(np, -1.0f)), 1.0f / denom);
}

void mx_hextilednormalmap(const KernelCall& call) {
    const auto& state = *static_cast<const TextureState*>(call.state);
    const OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        const HextileInputs in = hextileInputs(call, kHextiledNormalmapInputs, i);
        const Hextile h = hextileAt(in);
        const float strength = call.in(11).at(0, i);
        const bool flipG = call.in(12).at(0, i) != 0.0f;
        const V3 n = v3(call.in(13), i), t = v3(call.in(14), i), b = v3(call.in(15), i);
        float d[4];
        laneDefault(call.in(1), i, d);
        const V3 w = blendWeights({1.0f, 1.0f, 1.0f}, h.weights, in.falloff);
        const float weights[3] = {std::clamp(w.x, 0.0f, 1.0f), std::clamp(w.y, 0.0f, 1.0f), std::clamp(w.z, 0.0f, 1.0f)};
        V3 gradient{0.0f, 0.0f, 0.0f};
        for (int k = 0; k < 3; ++k) {
            float c[4];
            sampleTile(state, in, h, k, d, c);
            V3 nm{c[0], flipG ? 1.0f - c[1] : c[1], c[2]};
            nm = {2.0f * nm.x - 1.0f, 2.0f * nm.y - 1.0f, 2.0f * nm.z - 1.0f};
            const V3 tk = mul(axisRotate(n, -h.rotations[k], t), strength);
            const V3 bk = mul(axisRotate(n, -h.rotations[k], b), strength);
            const V3 nk = normalize(add(add(mul(tk, nm.x), mul(bk, nm.y)), mul(n, nm.z)));
            gradient = add(gradient, mul(normalToGradient(n, nk), weights[k]));
        }
        const V3 result = normalize(add(n, mul(gradient, -1.0f)));
        const float rgba[4] = {result.x, result.y, result.z, 0.0f};
        store(out, i, rgba);
    }
}

// Each kernel differentiates the input its texture coordinate comes from (texcoord, or latlongimage's
// viewdir): in a bake, the lookup's footprint is the change of that coordinate one texel further. Each
// reads the geometry too: the point's uv picks the tile of a UDIM set, so a lookup at a constant
// coordinate still varies from tile to tile and is never folded.
const eval::KernelDefinition kKernels[] = {
    {"mx_image", mx_image, prepareImage, true, 3},
    {"mx_latlongimage", mx_latlongimage, prepareLatlong, true, 2},
    {"mx_hextiledimage", mx_hextiledimage, prepareHextile, true, 2},
    {"mx_hextilednormalmap", mx_hextilednormalmap, prepareHextile, true, 2},
};
const eval::KernelRegistration kRegistration(kKernels, sizeof(kKernels) / sizeof(kKernels[0]));

}  // namespace
}  // namespace mxkit::stdlib_cpu
