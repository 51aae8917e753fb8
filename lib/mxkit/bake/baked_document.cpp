#include "mxkit/bake/baked_document.h"

#include <map>
#include <set>

#include "mxkit/eval/colorspace.h"
#include "mxkit/semantics/connections.h"
#include "mxkit/semantics/inheritance.h"
#include "mxkit/semantics/resolution.h"

namespace mxkit::bake {

namespace {

// A name not yet taken in the document being built.
std::string uniqueName(const std::string& wanted, std::set<std::string>& taken) {
    std::string name = wanted;
    for (int i = 2; taken.count(name); ++i) name = wanted + "_" + std::to_string(i);
    taken.insert(name);
    return name;
}

// Attributes of a node or input that say where a value comes from, or how to read it; a baked input drops
// them. Its colour space is the baked one's: a folded constant holds a working-space value (the document's
// colorspace), a baked image states its own on the image's file input.
bool isConnectionAttribute(const std::string& name) {
    return name == "nodename" || name == "nodegraph" || name == "output" || name == "interfacename" ||
           name == "value" || name == "channels" || name == "colorspace";
}

}  // namespace

Document makeBakedDocument(const Document& source, const std::vector<BakedMaterial>& materials,
                           const std::vector<BakedShader>& shaders, const std::string& workingColorspace) {
    Document doc;
    doc.root = makeElement("materialx");
    doc.root.setAttribute("version", source.version().empty() ? "1.39" : source.version());
    // Folded colours and float images hold working-space values, and srgb_texture images decode into it.
    if (!workingColorspace.empty()) doc.root.setAttribute("colorspace", workingColorspace);

    std::set<std::string> taken;
    for (const BakedShader& s : shaders) taken.insert(std::string(s.shader->name()));
    for (const BakedMaterial& m : materials) taken.insert(m.name);
    // Every shader goes to the top level: the source's top-level shaders keep their names, and one from a
    // nodegraph keeps its own unless another shader has it (the same shader of another instance, too).
    std::vector<std::string> names(shaders.size());
    std::set<std::string> named;
    auto topLevel = [&](const Element* e) {
        for (const Element& c : source.root.children)
            if (&c == e) return true;
        return false;
    };
    for (bool top : {true, false})
        for (std::size_t i = 0; i < shaders.size(); ++i) {
            if (topLevel(shaders[i].shader) != top) continue;
            std::string name(shaders[i].shader->name());
            if (!named.insert(name).second) named.insert(name = uniqueName(name, taken));
            names[i] = name;
        }

    for (std::size_t index = 0; index < shaders.size(); ++index) {
        const BakedShader& s = shaders[index];
        const std::string& shaderName = names[index];
        Element shader = makeElement(s.shader->category);
        for (const Attribute& a : s.shader->attributes) shader.setAttribute(a.name, a.value);
        shader.setAttribute("name", shaderName);
        std::map<std::string, std::string> readers;  // a baked input -> the node its image reaches it through
        for (const Element* in : s.shader->childElements("input")) {
            const BakedInput* baked = nullptr;
            for (const BakedInput& b : s.inputs)
                if (b.name == in->name()) baked = &b;
            if (!baked) {
                Element copy = *in;
                ElementPath from{&source.root, s.shader, in};
                std::string_view interfacename = in->attribute("interfacename");
                const bool viaInterface = !interfacename.empty();
                if (viaInterface) {
                    // The shader leaves its graph, or the document's interface (its top-level inputs) is
                    // not carried over: the input takes what the interface input holds (one that is
                    // connected was baked); with nothing there, the input goes and its default applies.
                    const ElementPath* holder = nullptr;
                    for (const ElementPath& p : s.interface)
                        if (!holder && p.back()->name() == interfacename && p.back()->hasAttribute("value")) holder = &p;
                    if (!holder) continue;
                    copy.removeAttribute("interfacename");
                    copy.setAttribute("value", holder->back()->attribute("value"));
                    from = *holder;
                }
                std::string_view space = activeColorSpace(from);
                if (eval::isColorManagedType(in->type()) && copy.hasAttribute("value") && !space.empty() &&
                    space != workingColorspace) {
                    // A colour value the source reads unconverted (its document states no colour space, so
                    // none is converted) stays unconverted under the working space the baked document states;
                    // an interface input's value keeps the space it had in its graph, inherited no longer.
                    if (source.root.attribute("colorspace").empty()) copy.setAttribute("colorspace", workingColorspace);
                    else if (viaInterface) copy.setAttribute("colorspace", space);
                }
                shader.addChild(std::move(copy));
                continue;
            }
            Element input = makeElement("input", baked->name);
            for (const Attribute& a : in->attributes)
                if (a.name != "name" && !isConnectionAttribute(a.name)) input.setAttribute(a.name, a.value);
            input.setAttribute("type", baked->type);
            if (baked->kind == BakedInput::Kind::Constant) {
                input.setAttribute("value", baked->value);
                // A working-space value: said so where the shader node states another space for its inputs.
                if (eval::isColorManagedType(baked->type) && !workingColorspace.empty() &&
                    !shader.attribute("colorspace").empty() && shader.attribute("colorspace") != workingColorspace)
                    input.setAttribute("colorspace", workingColorspace);
            } else if (!baked->sharesWith.empty()) {
                input.setAttribute("nodename", readers.at(baked->sharesWith));
            } else {
                Element image = makeElement("image", uniqueName(shaderName + "_" + baked->name, taken));
                image.setAttribute("type", baked->type);
                Element file = makeElement("input", "file");
                file.setAttribute("type", "filename");
                file.setAttribute("value", baked->file);
                if (!baked->colorspace.empty()) file.setAttribute("colorspace", baked->colorspace);
                image.addChild(std::move(file));
                std::string reader(image.name());
                doc.root.addChild(std::move(image));
                if (baked->normalMap) {
                    Element decode = makeElement("normalmap", uniqueName(reader + "_normalmap", taken));
                    decode.setAttribute("type", "vector3");
                    Element encoded = makeElement("input", "in");
                    encoded.setAttribute("type", "vector3");
                    encoded.setAttribute("nodename", reader);
                    decode.addChild(std::move(encoded));
                    reader = std::string(decode.name());
                    doc.root.addChild(std::move(decode));
                }
                input.setAttribute("nodename", reader);
                readers[baked->name] = reader;
            }
            shader.addChild(std::move(input));
        }
        doc.root.addChild(std::move(shader));
    }
    for (const BakedMaterial& m : materials) {
        if (!m.node) continue;
        Element material = makeElement(m.node->category);
        for (const Attribute& a : m.node->attributes) material.setAttribute(a.name, a.value);
        material.setAttribute("name", m.name);
        // Each input reaches its shader by name now, wherever the source reached it from.
        std::map<const Element*, std::size_t> shaderOf;
        for (const MaterialShader& ms : materialShaders(*m.node, source.root, nullptr, nullptr, m.graph))
            for (std::size_t i = 0; i < shaders.size(); ++i)
                if (shaders[i].shader == ms.shader && shaders[i].instance == m.instance) shaderOf.try_emplace(ms.input, i);
        for (const Element* in : m.node->childElements("input")) {
            Element copy = *in;
            if (auto found = shaderOf.find(in); found != shaderOf.end()) {
                for (const char* a : {"nodename", "nodegraph", "output"}) copy.removeAttribute(a);
                copy.setAttribute("nodename", names[found->second]);
            }
            material.addChild(std::move(copy));
        }
        doc.root.addChild(std::move(material));
    }
    return doc;
}

}  // namespace mxkit::bake
