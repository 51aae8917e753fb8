// Upgrading legacy documents (io/upgrade.h): one before/after case per MaterialX version step.

#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "mxkit/io/reader.h"
#include "mxkit/io/writer.h"
#include "mxkit/io/upgrade.h"

using namespace mxkit;

namespace {

Document read(const std::string& text) {
    ReadResult r = readDocumentFromString(text, "legacy.mtlx");
    REQUIRE(r.document);
    return std::move(*r.document);
}

// Attribute order carries no meaning in MaterialX; the expected documents list attributes as a person
// would write them, so both sides are put in one order before comparing.
void sortAttributes(Element& e) {
    std::stable_sort(e.attributes.begin(), e.attributes.end(),
                     [](const Attribute& a, const Attribute& b) { return a.name < b.name; });
    for (Element& c : e.children) sortAttributes(c);
}

std::string doc(const std::string& version, const std::string& body) {
    return "<?xml version=\"1.0\"?>\n<materialx version=\"" + version + "\">\n" + body + "</materialx>\n";
}

// Upgrades `before` (a document of `version`) and compares it with `after`, a 1.39 document.
void checkUpgrade(const std::string& version, const std::string& before, const std::string& after) {
    Document upgraded = read(doc(version, before));
    UpgradeResult result = upgradeDocument(upgraded);
    CHECK(result.status == UpgradeStatus::Upgraded);
    CHECK(result.fromVersion == version);
    Document expected = read(doc("1.39", after));
    Document got = upgraded;
    sortAttributes(got.root);
    sortAttributes(expected.root);
    INFO("upgraded:\n", writeDocumentToString(upgraded).text, "expected:\n", writeDocumentToString(expected).text);
    CHECK(got.root.sameContent(expected.root));

    // Written and read again, the upgraded document is what it was, and upgrading it again changes nothing.
    Document reread = read(writeDocumentToString(upgraded).text);
    CHECK(reread.root.sameContent(upgraded.root));
    CHECK(upgradeDocument(reread).status == UpgradeStatus::Current);
    CHECK(reread.root.sameContent(upgraded.root));
}

}  // namespace

TEST_CASE("upgrade 1.22: type vector is vector3") {
    checkUpgrade("1.22",
                 R"(<constant name="c" type="vector"><input name="value" type="vector" value="1, 2, 3"/></constant>)",
                 R"(<constant name="c" type="vector3"><input name="value" type="vector3" value="1, 2, 3"/></constant>)");
}

TEST_CASE("upgrade 1.23: shadername is node, assign is materialassign") {
    checkUpgrade("1.23",
                 R"(<shader name="sh" shadername="standard_surface"/>
                    <look name="l"><assign name="a" geom="/g"/></look>)",
                 R"(<nodedef name="sh" node="standard_surface"/>
                    <look name="l"><materialassign name="a" geom="/g" material="a"/></look>)");
}

TEST_CASE("upgrade 1.24: an input's graphname is opgraph") {
    checkUpgrade("1.24", R"(<add name="n" type="float"><input name="in1" type="float" graphname="g"/></add>)",
                 R"(<add name="n" type="float"><input name="in1" type="float" opgraph="g"/></add>)");
}

TEST_CASE("upgrade 1.25: a constant's color is its value") {
    checkUpgrade("1.25", R"(<constant name="c" type="float"><input name="color" type="float" value="0.5"/></constant>)",
                 R"(<constant name="c" type="float"><input name="value" type="float" value="0.5"/></constant>)");
}

TEST_CASE("upgrade 1.26: opgraph is nodegraph, opgraphnode parameters are connections") {
    checkUpgrade("1.26",
                 R"(<opgraph name="g">
                      <constant name="k" type="float"><parameter name="value" type="float" value="0.5"/></constant>
                      <multiply name="m" type="float"><parameter name="in1" type="opgraphnode" value="k"/></multiply>
                      <output name="o" type="float"><parameter name="in" type="opgraphnode" value="m"/></output>
                    </opgraph>)",
                 R"(<nodegraph name="g">
                      <constant name="k" type="float"><input name="value" type="float" value="0.5"/></constant>
                      <multiply name="m" type="float"><input name="in1" type="float" nodename="k"/></multiply>
                      <output name="o" type="float" nodename="m"/>
                    </nodegraph>)");
}

TEST_CASE("upgrade 1.26: a shader and its material become a shader node and a surfacematerial") {
    // The 1.22 form, as in MaterialX's syntax_1_22.mtlx: the shader's inputs name opgraph outputs.
    checkUpgrade("1.22",
                 R"(<opgraph name="g">
                      <constant name="k" type="float"><parameter name="color" type="float" value="0.5"/></constant>
                      <output name="o" type="float"><parameter name="in" type="opgraphnode" value="k"/></output>
                    </opgraph>
                    <shader name="sh" shadertype="surface" shadername="standard_surface">
                      <input name="base" graphoutput="o" graphname="g" type="float"/>
                    </shader>
                    <material name="mat"><shaderref name="sh" shadertype="surface"/></material>)",
                 R"(<nodegraph name="g">
                      <constant name="k" type="float"><input name="value" type="float" value="0.5"/></constant>
                      <output name="o" type="float" nodename="k"/>
                    </nodegraph>
                    <standard_surface name="sh" type="surfaceshader">
                      <input name="base" type="float" nodegraph="g" output="o"/>
                    </standard_surface>
                    <surfacematerial name="mat" type="material">
                      <input name="surfaceshader" type="surfaceshader" nodename="sh"/>
                    </surfacematerial>)");
}

TEST_CASE("upgrade 1.26: geomattr is geomprop, udims are gathered into a udimset") {
    checkUpgrade("1.26",
                 R"(<geominfo name="a" geom="/a"><geomattr name="udim" type="string" value="1002"/></geominfo>
                    <geominfo name="b" geom="/b"><geomattr name="udim" type="string" value="1001"/></geominfo>)",
                 R"(<geominfo name="a" geom="/a"><geomprop name="udim" type="string" value="1002"/></geominfo>
                    <geominfo name="b" geom="/b"><geomprop name="udim" type="string" value="1001"/></geominfo>
                    <geominfo name="geominfo1"><geomprop name="udimset" type="stringarray" value="1001, 1002"/></geominfo>)");
}

TEST_CASE("upgrade 1.34: matrix is matrix44, default is value, a materialassign names its material") {
    checkUpgrade("1.34",
                 R"(<nodedef name="ND_m" node="m"><input name="in" type="matrix" default="1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1"/><output name="out" type="matrix"/></nodedef>
                    <look name="l"><materialassign name="mat1" geom="/g"/></look>)",
                 R"(<nodedef name="ND_m" node="m"><input name="in" type="matrix44" value="1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1"/><output name="out" type="matrix44"/></nodedef>
                    <look name="l"><materialassign name="mat1" geom="/g" material="mat1"/></look>)");
}

TEST_CASE("upgrade 1.35: universal geomname, UDIM tokens, overrides, material and look inheritance") {
    checkUpgrade("1.35",
                 R"(<image name="img" type="color3"><input name="file" type="filename" value="t.%UDIM.png"/></image>
                    <geominfo name="gi" geom="/a"><geomprop name="g" type="geomname" value="*"/></geominfo>
                    <look name="base"/>
                    <look name="l"><lookinherit name="li" look="base"/></look>)",
                 R"(<image name="img" type="color3"><input name="file" type="filename" value="t.&lt;UDIM&gt;.png"/></image>
                    <geominfo name="gi" geom="/a"><geomprop name="g" type="geomname" value="/"/></geominfo>
                    <look name="base"/>
                    <look name="l" inherit="base"/>)");
}

TEST_CASE("upgrade 1.35: a material override binds the shader input of that public name") {
    // The 1.25 form, as in MaterialX's syntax_1_25.mtlx.
    checkUpgrade("1.25",
                 R"(<shader name="standard_surface" shadertype="surface" shaderprogram="standard_surface">
                      <input name="base" type="float" value="1.0" publicname="base_public"/>
                      <input name="coat" type="float" value="0.0" publicname="coat_public"/>
                    </shader>
                    <material name="carpaint">
                      <shaderref name="standard_surface" shadertype="surface"/>
                      <override name="base_public" type="float" value="0.5"/>
                    </material>)",
                 R"(<standard_surface name="standard_surface" type="surfaceshader">
                      <input name="base" type="float" value="0.5"/>
                    </standard_surface>
                    <surfacematerial name="carpaint" type="material">
                      <input name="surfaceshader" type="surfaceshader" nodename="standard_surface"/>
                    </surfacematerial>)");
}

TEST_CASE("upgrade 1.36: nodes renamed and re-signed") {
    checkUpgrade("1.36",
                 R"(<invert name="i" type="matrix33"><input name="in" type="matrix33" value="1, 0, 0, 0, 1, 0, 0, 0, 1"/></invert>
                    <invert name="f" type="float"><input name="in" type="float" value="0.5"/></invert>
                    <rotate name="r2" type="vector2"><input name="amount" type="float" value="1"/></rotate>
                    <rotate name="r3" type="vector3"><parameter name="axis" type="vector3" value="0, 1, 0"/></rotate>
                    <compare name="c" type="float">
                      <input name="intest" type="float" value="0.5"/>
                      <parameter name="cutoff" type="float" value="0.6"/>
                      <input name="in1" type="float" value="1"/>
                      <input name="in2" type="float" value="0"/>
                    </compare>
                    <transformpoint name="tp" type="vector3"><input name="mat" type="matrix44" value="1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1"/></transformpoint>
                    <transformvector name="tv" type="vector3"><parameter name="fromspace" type="string" value="object"/></transformvector>
                    <combine name="c3" type="color3"><input name="in1" type="float"/><input name="in3" type="float"/></combine>
                    <combine name="c2" type="vector2"><input name="in1" type="float"/></combine>
                    <separate name="s" type="multioutput"><input name="in" type="color4" value="1, 2, 3, 4"/></separate>
                    <geomattrvalue name="gv" type="integer" attrname="surfid"/>)",
                 R"(<invertmatrix name="i" type="matrix33"><input name="in" type="matrix33" value="1, 0, 0, 0, 1, 0, 0, 0, 1"/></invertmatrix>
                    <invert name="f" type="float"><input name="in" type="float" value="0.5"/></invert>
                    <rotate2d name="r2" type="vector2"><input name="amount" type="float" value="1"/></rotate2d>
                    <rotate3d name="r3" type="vector3"><input name="axis" type="vector3" value="0, 1, 0"/></rotate3d>
                    <ifgreatereq name="c" type="float">
                      <input name="value1" type="float" value="0.5"/>
                      <input name="value2" type="float" value="0.6"/>
                      <input name="in2" type="float" value="1"/>
                      <input name="in1" type="float" value="0"/>
                    </ifgreatereq>
                    <transformmatrix name="tp" type="vector3"><input name="mat" type="matrix44" value="1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1"/></transformmatrix>
                    <transformvector name="tv" type="vector3"><input name="fromspace" type="string" value="object"/></transformvector>
                    <combine3 name="c3" type="color3"><input name="in1" type="float"/><input name="in3" type="float"/></combine3>
                    <combine2 name="c2" type="vector2"><input name="in1" type="float"/></combine2>
                    <separate4 name="s" type="multioutput"><input name="in" type="color4" value="1, 2, 3, 4"/></separate4>
                    <geompropvalue name="gv" type="integer" geomprop="surfid"/>)");
}

TEST_CASE("upgrade 1.36: nodedef types are outputs, backdrop nodes are backdrops, geomattr is geomprop") {
    checkUpgrade("1.36",
                 R"(<nodedef name="ND_a" node="a" type="float" defaultinput="in"><input name="in" type="float"/></nodedef>
                    <nodedef name="ND_b" node="b" type="multioutput"><output name="x" type="float"/></nodedef>
                    <backdrop name="bd"><parameter name="contains" type="string" value="n1"/><parameter name="width" type="float" value="20"/></backdrop>
                    <geominfo name="gi" geom="/a"><geomattr name="surfid" type="integer" value="15"/></geominfo>)",
                 R"(<nodedef name="ND_a" node="a"><input name="in" type="float"/><output name="out" type="float" defaultinput="in"/></nodedef>
                    <nodedef name="ND_b" node="b"><output name="x" type="float"/></nodedef>
                    <backdrop name="bd" contains="n1" width="20"/>
                    <geominfo name="gi" geom="/a"><geomprop name="surfid" type="integer" value="15"/></geominfo>)");
}

TEST_CASE("upgrade 1.37: color2 is vector2, its r and a channels x and y") {
    checkUpgrade("1.37",
                 R"(<constant name="k" type="color2"><input name="value" type="color2" value="0.2, 0.7"/></constant>
                    <add name="a" type="float"><input name="in1" type="float" nodename="k" channels="a"/></add>)",
                 R"(<constant name="k" type="vector2"><input name="value" type="vector2" value="0.2, 0.7"/></constant>
                    <extract name="swizzle" type="float"><input name="in" type="vector2" nodename="k"/><input name="index" type="integer" value="1"/></extract>
                    <add name="a" type="float"><input name="in1" type="float" nodename="swizzle"/></add>)");
}

TEST_CASE("upgrade 1.37: BSDF nodes renamed, base layering is a layer node, conductor takes artistic_ior") {
    checkUpgrade("1.37",
                 R"(<nodegraph name="g">
                      <diffuse_brdf name="d" type="BSDF"><input name="color" type="color3" value="1, 0, 0"/></diffuse_brdf>
                      <dielectric_brdf name="top" type="BSDF"><input name="ior" type="float" value="1.5"/><input name="base" type="BSDF" nodename="d"/></dielectric_brdf>
                      <dielectric_btdf name="t" type="BSDF"><input name="interior" type="VDF"/></dielectric_btdf>
                      <conductor_brdf name="c" type="BSDF"><input name="reflectivity" type="color3" value="0.9, 0.6, 0.3"/><input name="roughness" type="vector2" value="0.1, 0.1"/></conductor_brdf>
                      <surface name="s" type="surfaceshader"><input name="bsdf" type="BSDF" nodename="top"/></surface>
                      <output name="out" type="surfaceshader" nodename="s"/>
                    </nodegraph>)",
                 R"(<nodegraph name="g">
                      <oren_nayar_diffuse_bsdf name="d" type="BSDF"><input name="color" type="color3" value="1, 0, 0"/></oren_nayar_diffuse_bsdf>
                      <dielectric_bsdf name="top__layer_top" type="BSDF"><input name="ior" type="float" value="1.5"/></dielectric_bsdf>
                      <layer name="top" type="BSDF"><input name="top" type="BSDF" nodename="top__layer_top"/><input name="base" type="BSDF" nodename="d"/></layer>
                      <dielectric_bsdf name="t" type="BSDF"><input name="scatter_mode" type="string" value="T"/></dielectric_bsdf>
                      <artistic_ior name="c__artistic_ior" type="multioutput">
                        <output name="ior" type="color3"/><output name="extinction" type="color3"/>
                        <input name="reflectivity" type="color3" value="0.9, 0.6, 0.3"/>
                      </artistic_ior>
                      <conductor_bsdf name="c" type="BSDF">
                        <input name="roughness" type="vector2" value="0.1, 0.1"/>
                        <input name="ior" type="color3" nodename="c__artistic_ior" output="ior"/>
                        <input name="extinction" type="color3" nodename="c__artistic_ior" output="extinction"/>
                      </conductor_bsdf>
                      <surface name="s" type="surfaceshader"><input name="bsdf" type="BSDF" nodename="top"/></surface>
                      <output name="out" type="surfaceshader" nodename="s"/>
                    </nodegraph>)");
}

TEST_CASE("upgrade 1.37: a vector3 taken from artistic_ior goes through a convert node") {
    checkUpgrade("1.37",
                 R"(<artistic_ior name="a" type="multioutput"><output name="ior" type="vector3"/><output name="extinction" type="vector3"/></artistic_ior>
                    <add name="n" type="vector3"><input name="in1" type="vector3" nodename="a" output="ior"/></add>)",
                 R"(<artistic_ior name="a" type="multioutput"><output name="ior" type="color3"/><output name="extinction" type="color3"/></artistic_ior>
                    <convert name="n__convert_ior" type="vector3"><input name="in" type="color3" nodename="a" output="ior"/></convert>
                    <add name="n" type="vector3"><input name="in1" type="vector3" nodename="n__convert_ior"/></add>)");
}

TEST_CASE("upgrade 1.37: atan2's inputs swap, parameters are inputs, nodegraph names do not clash") {
    checkUpgrade("1.37",
                 R"(<atan2 name="t" type="float"><input name="in1" type="float" value="0.5"/><input name="in2" type="float" value="1"/></atan2>
                    <nodedef name="ND_n" node="n"><parameter name="p" type="float" value="1"/><output name="out" type="float"/></nodedef>
                    <nodegraph name="NG_n" nodedef="ND_n" version="1.0">
                      <constant name="p" type="float"><parameter name="value" type="float" value="2"/></constant>
                      <add name="sum" type="float"><input name="in1" type="float" interfacename="p"/><input name="in2" type="float" nodename="p"/></add>
                      <output name="out" type="float" nodename="sum"/>
                    </nodegraph>)",
                 R"(<atan2 name="t" type="float"><input name="inx" type="float" value="0.5"/><input name="iny" type="float" value="1"/></atan2>
                    <nodedef name="ND_n" node="n"><input name="p" type="float" value="1" uniform="true"/><output name="out" type="float"/></nodedef>
                    <nodegraph name="NG_n" nodedef="ND_n">
                      <constant name="p2" type="float"><input name="value" type="float" value="2"/></constant>
                      <add name="sum" type="float"><input name="in1" type="float" interfacename="p"/><input name="in2" type="float" nodename="p2"/></add>
                      <output name="out" type="float" nodename="sum"/>
                    </nodegraph>)");
}

TEST_CASE("upgrade 1.37: a material with a shaderref and bindinputs") {
    // As in MaterialX's syntax_1_37.mtlx: the shaderref names its node; the nodedef is the document's.
    checkUpgrade("1.37",
                 R"(<nodedef name="ND_ex" node="ex"><input name="c" type="color3" value="0.18, 0.18, 0.18"/><output name="out" type="surfaceshader"/></nodedef>
                    <material name="M_ex"><shaderref name="SR_ex" node="ex"><bindinput name="c" type="color3" value="0.2, 0.2, 0.6"/></shaderref></material>)",
                 R"(<nodedef name="ND_ex" node="ex"><input name="c" type="color3" value="0.18, 0.18, 0.18"/><output name="out" type="surfaceshader"/></nodedef>
                    <ex name="SR_ex" type="surfaceshader"><input name="c" type="color3" value="0.2, 0.2, 0.6"/></ex>
                    <surfacematerial name="M_ex" type="material"><input name="surfaceshader" type="surfaceshader" nodename="SR_ex"/></surfacematerial>)");
}

TEST_CASE("upgrade 1.37: a shaderref naming no shader is kept as written and reported") {
    // No node= and no nodedef of that name: MaterialX would make a node with an empty category, which no
    // file can hold. The second shaderref's name is taken by the first one's shader.
    const std::string before = R"(<material name="m"><shaderref name="sr" node="ex"/><shaderref name="sr"/></material>)";
    checkUpgrade("1.37", before,
                 R"(<ex name="sr" type="surfaceshader"/><shaderref name="sr2"/>
                    <surfacematerial name="m" type="material"><input name="surfaceshader" type="surfaceshader" nodename="sr"/></surfacematerial>)");
    Document upgraded = read(doc("1.37", before));
    UpgradeResult result = upgradeDocument(upgraded);
    REQUIRE(result.diagnostics.size() == 1);
    CHECK(result.diagnostics[0].location.line == 3);
    CHECK(result.diagnostics[0].message.find("shaderref 'sr' names no shader") != std::string::npos);
    CHECK(result.diagnostics[0].message.find("renamed 'sr2'") != std::string::npos);
    CHECK_FALSE(writeDocumentToString(upgraded).error);

    // Alone in its material, it still leaves a material (with no shader), as MaterialX does.
    checkUpgrade("1.37", R"(<material name="m"><shaderref name="sr"/></material>)",
                 R"(<shaderref name="sr"/><surfacematerial name="m" type="material"/>)");
}

TEST_CASE("upgrade 1.38: channels become swizzles, swizzles become extract, convert, combine and constant") {
    checkUpgrade("1.38",
                 R"(<constant name="k" type="color3"><input name="value" type="color3" value="0.1, 0.2, 0.3"/></constant>
                    <add name="a" type="color3"><input name="in1" type="color3" nodename="k" channels="bgr"/></add>
                    <swizzle name="s1" type="color3"><input name="in" type="color3" value="0.4, 0.5, 0.6"/><input name="channels" type="string" value="bgr"/></swizzle>
                    <swizzle name="s2" type="color4" nodedef="ND_swizzle_color3_color4"><input name="in" type="color3" nodename="k"/><input name="channels" type="string" value="rgb1"/></swizzle>
                    <swizzle name="s3" type="vector3"><input name="in" type="float" nodename="f"/><input name="channels" type="string" value="x0x"/></swizzle>
                    <swizzle name="s4" type="float"><input name="in" type="vector3" nodename="v"/><input name="channels" type="string" value="z"/></swizzle>
                    <swizzle name="s5" type="color4"><input name="in" type="color3" nodename="k"/><input name="channels" type="string" value="rgb"/></swizzle>
                    <constant name="f" type="float"><input name="value" type="float" value="0.5"/></constant>
                    <constant name="v" type="vector3"><input name="value" type="vector3" value="1, 2, 3"/></constant>)",
                 R"(<constant name="k" type="color3"><input name="value" type="color3" value="0.1, 0.2, 0.3"/></constant>
                    <separate3 name="separate" type="multioutput"><input name="in" type="color3" nodename="k"/></separate3>
                    <combine3 name="swizzle" type="color3">
                      <input name="in1" type="float" nodename="separate" output="outb"/>
                      <input name="in2" type="float" nodename="separate" output="outg"/>
                      <input name="in3" type="float" nodename="separate" output="outr"/>
                    </combine3>
                    <add name="a" type="color3"><input name="in1" type="color3" nodename="swizzle"/></add>
                    <constant name="s1" type="color3"><input name="value" type="color3" value="0.6, 0.5, 0.4"/></constant>
                    <separate3 name="separate2" type="multioutput"><input name="in" type="color3" nodename="k"/></separate3>
                    <combine4 name="s2" type="color4">
                      <input name="in1" type="float" nodename="separate2" output="outr"/>
                      <input name="in2" type="float" nodename="separate2" output="outg"/>
                      <input name="in3" type="float" nodename="separate2" output="outb"/>
                      <input name="in4" type="float" value="1"/>
                    </combine4>
                    <combine3 name="s3" type="vector3">
                      <input name="in1" type="float" nodename="f"/>
                      <input name="in2" type="float" value="0"/>
                      <input name="in3" type="float" nodename="f"/>
                    </combine3>
                    <extract name="s4" type="float"><input name="in" type="vector3" nodename="v"/><input name="index" type="integer" value="2"/></extract>
                    <convert name="s5" type="color4"><input name="in" type="color3" nodename="k"/></convert>
                    <constant name="f" type="float"><input name="value" type="float" value="0.5"/></constant>
                    <constant name="v" type="vector3"><input name="value" type="vector3" value="1, 2, 3"/></constant>)");
}

TEST_CASE("upgrade 1.38: channels on a nodegraph output, and a float read as a float") {
    checkUpgrade("1.38",
                 R"(<nodegraph name="g">
                      <constant name="k" type="vector3"><input name="value" type="vector3" value="1, 2, 3"/></constant>
                      <constant name="f" type="float"><input name="value" type="float" value="1"/></constant>
                      <add name="a" type="float"><input name="in1" type="float" nodename="f" channels="x"/></add>
                      <output name="out" type="float" nodename="k" channels="y"/>
                    </nodegraph>)",
                 R"(<nodegraph name="g">
                      <constant name="k" type="vector3"><input name="value" type="vector3" value="1, 2, 3"/></constant>
                      <constant name="f" type="float"><input name="value" type="float" value="1"/></constant>
                      <add name="a" type="float"><input name="in1" type="float" nodename="f"/></add>
                      <extract name="swizzle" type="float"><input name="in" type="vector3" nodename="k"/><input name="index" type="integer" value="1"/></extract>
                      <output name="out" type="float" nodename="swizzle"/>
                    </nodegraph>)");
}

TEST_CASE("upgrade 1.38: normalmap loses its space, atan2's inputs are iny and inx, switch keeps in range") {
    checkUpgrade("1.38",
                 R"(<normalmap name="n1" type="vector3" nodedef="ND_normalmap"><input name="space" type="string" value="tangent"/></normalmap>
                    <normalmap name="n2" type="vector3"><input name="in" type="vector3" value="0.5, 0.5, 1"/><input name="space" type="string" value="object"/></normalmap>
                    <normalmap name="n3" type="vector3"><input name="normal" type="vector3" value="0, 0, 1"/></normalmap>
                    <atan2 name="t" type="float"><input name="in1" type="float" value="0.5"/><input name="in2" type="float" value="1"/></atan2>
                    <switch name="sw" type="float"><input name="which" type="integer" value="7"/></switch>)",
                 R"(<normalmap name="n1" type="vector3" nodedef="ND_normalmap_float"/>
                    <multiply name="multiply" type="vector3"><input name="in1" type="vector3" value="0.5, 0.5, 1"/><input name="in2" type="float" value="2"/></multiply>
                    <subtract name="subtract" type="vector3"><input name="in1" type="vector3" nodename="multiply"/><input name="in2" type="float" value="1"/></subtract>
                    <normalize name="n2" type="vector3"><input name="in" type="vector3" nodename="subtract"/></normalize>
                    <crossproduct name="normalmap_cross" type="vector3"><input name="in1" type="vector3" value="0, 0, 1"/></crossproduct>
                    <normalize name="normalmap_cross_norm" type="vector3"><input name="in" type="vector3" nodename="normalmap_cross"/></normalize>
                    <normalmap name="n3" type="vector3"><input name="normal" type="vector3" value="0, 0, 1"/><input name="bitangent" type="vector3" nodename="normalmap_cross_norm"/></normalmap>
                    <atan2 name="t" type="float"><input name="iny" type="float" value="0.5"/><input name="inx" type="float" value="1"/></atan2>
                    <switch name="sw" type="float"><input name="which" type="integer" value="0"/></switch>)");
}

TEST_CASE("upgrade 1.38: a thin film layered over BSDFs becomes their thin-film inputs") {
    checkUpgrade("1.38",
                 R"(<nodegraph name="g">
                      <thin_film_bsdf name="tf" type="BSDF"><input name="thickness" type="float" value="550"/><input name="ior" type="float" value="1.4"/></thin_film_bsdf>
                      <dielectric_bsdf name="d" type="BSDF"><input name="ior" type="float" value="1.5"/></dielectric_bsdf>
                      <layer name="l" type="BSDF"><input name="top" type="BSDF" nodename="tf"/><input name="base" type="BSDF" nodename="d"/></layer>
                      <subsurface_bsdf name="ss" type="BSDF"><input name="radius" type="vector3" value="1, 0.5, 0.25"/></subsurface_bsdf>
                      <mix name="m" type="BSDF"><input name="fg" type="BSDF" nodename="l"/><input name="bg" type="BSDF" nodename="ss"/></mix>
                    </nodegraph>)",
                 R"(<nodegraph name="g">
                      <dielectric_bsdf name="d" type="BSDF"><input name="ior" type="float" value="1.5"/><input name="thinfilm_thickness" type="float" value="550"/><input name="thinfilm_ior" type="float" value="1.4"/></dielectric_bsdf>
                      <convert name="convert" type="color3"><input name="in" type="vector3" value="1, 0.5, 0.25"/></convert>
                      <subsurface_bsdf name="ss" type="BSDF"><input name="radius" type="color3" nodename="convert"/></subsurface_bsdf>
                      <mix name="m" type="BSDF"><input name="fg" type="BSDF" nodename="d"/><input name="bg" type="BSDF" nodename="ss"/></mix>
                    </nodegraph>)");
}

TEST_CASE("upgrade: a 1.39 document, one without a version, and an unsupported version pass unchanged") {
    for (std::string version : {"1.39", "1.40"}) {
        Document d = read(doc(version, R"(<swizzle name="s" type="float"/>)"));
        Document before = d;
        CHECK(upgradeDocument(d).status == UpgradeStatus::Current);
        CHECK(d.root.sameContent(before.root));
    }
    Document none = read("<materialx><swizzle name=\"s\" type=\"float\"/></materialx>");
    CHECK(upgradeDocument(none).status == UpgradeStatus::Current);
    for (std::string version : {"1.30", "1.21", "0.9", "x"}) {
        Document d = read(doc(version, R"(<rotate name="r" type="vector2"/>)"));
        Document before = d;
        UpgradeResult r = upgradeDocument(d);
        CHECK(r.status == (version == "x" ? UpgradeStatus::Current : UpgradeStatus::Unsupported));
        CHECK(d.root.sameContent(before.root));
    }
}

TEST_CASE("upgrade: upgraded elements keep the location of what they came from") {
    Document d = read(doc("1.37", "<material name=\"m\">\n"
                                  "  <shaderref name=\"sr\" node=\"standard_surface\">\n"
                                  "    <bindinput name=\"base\" type=\"float\" value=\"0.5\"/>\n"
                                  "  </shaderref>\n"
                                  "</material>\n"
                                  "<add name=\"a\" type=\"color3\"><input name=\"in1\" type=\"color3\" nodename=\"k\" channels=\"rrr\"/></add>\n"
                                  "<constant name=\"k\" type=\"float\"/>\n"));
    upgradeDocument(d);
    const Element* shader = d.root.findChild("sr");
    REQUIRE(shader);
    CHECK(shader->is("standard_surface"));
    CHECK(shader->location.line == 4);
    const Element* base = shader->findChild("base");
    REQUIRE(base);
    CHECK(base->location.line == 5);
    CHECK(base->findAttribute("value")->location.line == 5);
    const Element* material = d.root.findChild("m");
    REQUIRE(material);
    CHECK(material->location.line == 3);
    CHECK(material->findChild("surfaceshader")->location.line == 4);
    const Element* swizzle = d.root.findChild("swizzle");
    REQUIRE(swizzle);
    CHECK(swizzle->location.line == 8);
    CHECK(swizzle->location.column > 40);  // the channels attribute it was made from
    CHECK(d.root.findAttribute("version")->location.line == 2);
}

TEST_CASE("upgrade: a large graph of channels upgrades node for node") {
    // Each channels attribute makes one node; names and placement are worked out without rescanning the
    // graph (a 20,000-node document upgrades in well under a second; quadratic work took minutes).
    constexpr int kNodes = 20000;
    std::string body = "<constant name=\"k\" type=\"vector3\"><input name=\"value\" type=\"vector3\" value=\"1, 2, 3\"/></constant>\n";
    for (int i = 0; i < kNodes; ++i)
        body += "<add name=\"a" + std::to_string(i) + "\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"k\" channels=\"z\"/></add>\n";
    Document d = read(doc("1.38", body));
    REQUIRE(upgradeDocument(d).status == UpgradeStatus::Upgraded);
    std::vector<const Element*> children = d.root.childElements();
    REQUIRE(children.size() == 2 * kNodes + 1);
    // In order: k, then each add preceded by the extract made for it.
    CHECK(children[1]->is("extract"));
    CHECK(children[1]->name() == "swizzle");
    CHECK(children[2]->name() == "a0");
    CHECK(children[3]->name() == "swizzle2");
    CHECK(children[2 * kNodes]->name() == "a" + std::to_string(kNodes - 1));
    CHECK(children[2 * kNodes]->findChild("in1")->attribute("nodename") == children[2 * kNodes - 1]->name());
}

TEST_CASE("upgrade 1.38: a port's upstream node is found as the semantic layer reads connections") {
    // The upgrade reads nodename, nodegraph and output with the semantic layer's reading
    // (model/connection.h): output= alone names the document's output, and nodegraph= a nodegraph nested
    // in the port's graph first. Both reach a float node here, so channels="x" on a float input goes.
    checkUpgrade("1.38",
                 R"(<constant name="c" type="float"><input name="value" type="float" value="0.5"/></constant>
                    <output name="o" type="float" nodename="c"/>
                    <add name="a" type="float"><input name="in1" type="float" output="o" channels="x"/></add>
                    <nodegraph name="outer">
                      <nodegraph name="inner">
                        <constant name="k" type="float"><input name="value" type="float" value="0.5"/></constant>
                        <output name="o" type="float" nodename="k"/>
                      </nodegraph>
                      <add name="b" type="float"><input name="in1" type="float" nodegraph="inner" output="o" channels="x"/></add>
                      <output name="out" type="float" nodename="b"/>
                    </nodegraph>)",
                 R"(<constant name="c" type="float"><input name="value" type="float" value="0.5"/></constant>
                    <output name="o" type="float" nodename="c"/>
                    <add name="a" type="float"><input name="in1" type="float" output="o"/></add>
                    <nodegraph name="outer">
                      <nodegraph name="inner">
                        <constant name="k" type="float"><input name="value" type="float" value="0.5"/></constant>
                        <output name="o" type="float" nodename="k"/>
                      </nodegraph>
                      <add name="b" type="float"><input name="in1" type="float" nodegraph="inner" output="o"/></add>
                      <output name="out" type="float" nodename="b"/>
                    </nodegraph>)");
}
