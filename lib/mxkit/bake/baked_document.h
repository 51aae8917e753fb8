#pragma once
// The document that goes with a material bake: the same materials and shader nodes, each baked input
// reading its image through a standard <image> node (a relative file path, "<UDIM>" for tiled images, the
// image's colorspace on colour images), folded inputs holding their constant, an input of a shader moved out
// of its nodegraph that read the graph's interface holding the interface input's value (an implementation
// graph's: its instance's, else its nodedef's; or nothing, so that the shader's nodedef default applies),
// every other input as it was.
// An encoded normal image is decoded by a normalmap node between the image and the input; inputs that
// share an image connect to the same node.
// It uses nothing but the standard libraries (no nodegraphs, no custom nodes, no XIncludes), except for
// the definitions of the document's own shader nodes, which the baker adds afterwards (baker.cpp).

#include <string>
#include <vector>

#include "mxkit/model/document.h"

namespace mxkit::bake {

struct BakedInput {
    std::string name, type;
    enum class Kind { Image, Constant } kind = Kind::Image;
    std::string file;        // Image: relative to the baked document, "<UDIM>" where tiled
    std::string colorspace;  // Image: set on colour images only
    std::string value;       // Constant
    bool normalMap = false;  // Image: an encoded tangent-space normal, read through a normalmap node
    std::string sharesWith;  // Image: another input of the shader whose image (node) this one reads
};

struct BakedShader {
    const Element* shader = nullptr;  // the source shader node
    const Element* graph = nullptr;   // the source nodegraph holding it; null for a top-level shader
    std::vector<BakedInput> inputs;   // the inputs that were connected to graphs
    // For a shader of an implementation graph, the material instancing the graph (each instance's shader
    // is baked apart); null otherwise.
    const Element* instance = nullptr;
    // What the shader's interfacenames read, each with its path from the root (for the colour space in
    // force): the inputs of the graph holding it, or the document's top-level inputs; for a shader of an
    // implementation graph, its instance's inputs, then its nodedef's. The first of the name holding a value
    // gives the baked input its value.
    std::vector<std::vector<const Element*>> interface;
};

// A material to carry over: its name, and the material node of `source` whose inputs name its shaders
// (the material itself, or the material node of the graph implementing its nodedef), with that node's graph
// (null for the document root).
struct BakedMaterial {
    std::string name;
    const Element* node = nullptr;
    const Element* graph = nullptr;
    const Element* instance = nullptr;  // as BakedShader::instance for the shaders `node` names
};

// `materials` are the source materials to carry over (their inputs name shaders among `shaders`).
// `workingColorspace` is the space the bake took colours from (semantics/inheritance.h workingColorSpace);
// the baked document states it, so that a reader decodes srgb_texture images into that space whatever it
// takes as the default.
Document makeBakedDocument(const Document& source, const std::vector<BakedMaterial>& materials,
                           const std::vector<BakedShader>& shaders, const std::string& workingColorspace);

}  // namespace mxkit::bake
