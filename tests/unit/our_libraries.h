#pragma once
// Helpers for tests over mxkit's own libraries/ (the embedded libraries).

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mxkit/library/default_libraries.h"
#include "mxkit/library/naming.h"
#include "mxkit/resolve/loader.h"

namespace ourlibs {

inline std::filesystem::path root() {
    auto found = mxkit::embeddedLibraryRoot();
    REQUIRE_MESSAGE(found, "the embedded libraries/ folder was not found");
    return *found;
}

// One library file with its XIncludes expanded; fails the test on any error.
inline mxkit::Document load(const std::string& relative) {
    mxkit::SearchPath searchPath;
    searchPath.addLibraryRoot(root());
    mxkit::LoadResult loaded = mxkit::loadDocument(root() / relative, searchPath);
    REQUIRE_MESSAGE(loaded.document, "cannot load " << relative);
    for (const mxkit::Diagnostic& d : loaded.diagnostics)
        CHECK_MESSAGE(d.severity != mxkit::Severity::Error, mxkit::formatDiagnostic(d));
    return std::move(*loaded.document);
}

// Every .mtlx file of libraries/, relative to it, sorted.
inline std::vector<std::string> files() {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(root()))
        if (e.is_regular_file() && e.path().extension() == ".mtlx")
            out.push_back(std::filesystem::relative(e.path(), root()).generic_string());
    std::sort(out.begin(), out.end());
    return out;
}

// The definition files: <lib>/<lib>_defs.mtlx, which XInclude the rest of their library's definitions.
inline const std::vector<std::string>& definitionFiles() {
    static const std::vector<std::string> list = {"stdlib/stdlib_defs.mtlx", "pbrlib/pbrlib_defs.mtlx",
                                                  "bxdf/bxdf_defs.mtlx",     "lights/lights_defs.mtlx",
                                                  "nprlib/nprlib_defs.mtlx", "cmlib/cmlib_defs.mtlx",
                                                  "targets/targets_defs.mtlx"};
    return list;
}

// The signature naming.h judges a nodedef's name by; outputs come from the inherited nodedef when the
// nodedef declares none.
inline mxkit::DefinitionSignature signatureOf(const mxkit::Element& nodedef,
                                              const std::map<std::string, const mxkit::Element*>& byName) {
    mxkit::DefinitionSignature s;
    s.node = std::string(nodedef.attribute("node"));
    s.target = std::string(nodedef.attribute("target"));
    s.version = std::string(nodedef.attribute("version"));
    for (const mxkit::Element* in : nodedef.childElements("input")) s.inputTypes.emplace_back(in->type());
    const mxkit::Element* withOutputs = &nodedef;
    for (int depth = 0; withOutputs && withOutputs->childElements("output").empty() && depth < 8; ++depth) {
        auto parent = byName.find(std::string(withOutputs->attribute("inherit")));
        withOutputs = parent == byName.end() ? nullptr : parent->second;
    }
    if (withOutputs)
        for (const mxkit::Element* out : withOutputs->childElements("output")) s.outputTypes.emplace_back(out->type());
    std::size_t sameNode = 0;
    for (const auto& [name, other] : byName) sameNode += other->attribute("node") == nodedef.attribute("node");
    s.onlyDefinition = sameNode == 1;
    return s;
}

}  // namespace ourlibs
