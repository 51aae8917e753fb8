// The official libraries mxkit embeds beyond stdlib, pbrlib and bxdf's shaders: lights, nprlib, cmlib and
// bxdf's Lama and translation nodes. Their interfaces are compared with the official ones by the corpus test
// test_library_interfaces.cpp; here, that the CPU evaluator can run every one of them that computes data.
#include <doctest/doctest.h>

#include <map>
#include <set>
#include <string>

#include "our_libraries.h"

using namespace mxkit;

TEST_CASE("lights, nprlib, cmlib, Lama and translation: one CPU implementation for each data-typed nodedef") {
    const std::set<std::string> closures = {"BSDF", "EDF", "VDF", "surfaceshader", "displacementshader",
                                            "volumeshader", "lightshader", "material"};
    std::vector<Document> defs;
    for (const char* file : {"lights/lights_defs.mtlx", "nprlib/nprlib_defs.mtlx", "cmlib/cmlib_defs.mtlx",
                             "bxdf/bxdf_lama.mtlx", "bxdf/bxdf_translation.mtlx"})
        defs.push_back(ourlibs::load(file));
    // What implements a nodedef for the cpu target: a cpu implementation, or a nodegraph (which any target
    // can run once its nodes have implementations).
    std::map<std::string, std::vector<std::string>> implementers;
    for (const char* file : {"nprlib/cpu/nprlib_cpu_impl.mtlx", "cmlib/cpu/cmlib_cpu_impl.mtlx"}) {
        Document impls = ourlibs::load(file);
        for (const Element* im : impls.root.childElements("implementation")) {
            CHECK(im->attribute("target") == "cpu");
            implementers[std::string(im->attribute("nodedef"))].emplace_back(im->name());
        }
    }
    for (const Document& d : defs)
        for (const Element* ng : d.root.childElements("nodegraph"))
            implementers[std::string(ng->attribute("nodedef"))].emplace_back(ng->name());

    std::size_t data = 0, closureTyped = 0;
    for (const Document& d : defs)
        for (const Element* nd : d.root.childElements("nodedef")) {
            std::string name(nd->name());
            bool isData = true;
            for (const Element* out : nd->childElements("output")) isData = isData && !closures.count(std::string(out->type()));
            auto at = implementers.find(name);
            std::size_t count = at == implementers.end() ? 0 : at->second.size();
            if (isData) {
                ++data;
                CHECK_MESSAGE(count == 1, name << " has " << count << " CPU implementations, not 1");
            } else {
                ++closureTyped;
                CHECK_MESSAGE(count == 0, name << " computes a closure or shader, yet has a CPU implementation");
            }
            if (at != implementers.end()) implementers.erase(at);
        }
    for (const auto& [nodedef, names] : implementers) FAIL_CHECK(names.front() << " implements unknown nodedef " << nodedef);
    // nprlib 3, cmlib 20, translation 4; lights 3, Lama 15.
    CHECK(data == 3 + 20 + 4);
    CHECK(closureTyped == 3 + 15);
}
