// spec/unknown-colorspace: a colorspace attribute naming no known colour space.
#include "mxkit/image/image_io.h"
#include "mxkit/lint/context.h"
#include "mxkit/model/colorspaces.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    const Element& root = context.document->root;
    // With an OCIO configuration any of its spaces may be named; mxlint cannot know them.
    if (root.hasAttribute("cmsconfig")) return;
    auto test = [&](const Element& e) {
        const Attribute* space = e.findAttribute("colorspace");
        if (!space || isUnmanagedColorSpace(space->value) || isStandardColorSpace(space->value)) return;
        // The evaluator's colour configuration, asked only for a name that is not MaterialX's: without
        // $OCIO nothing is loaded, so a clean document lints as fast as ever.
        const image::ConfigColorSpace configured = image::findConfigColorSpace(space->value);
        if (configured.known) return;
        std::string where = "MaterialX's default spaces: lin_rec709, srgb_texture, acescg, g22_rec709, ...";
        if (!configured.config.empty()) where = "in neither MaterialX's default spaces nor " + configured.config;
        if (!configured.error.empty()) where += "; " + configured.error;
        findings.add(e, "unknown colour space '" + space->value + "' (" + where + ")", &space->location);
    };
    test(root);
    forEachElement(root, [&](const Element& e, const std::vector<const Element*>&) { test(e); });
}

const RuleRegistration registration{{
    "spec/unknown-colorspace", Severity::Warning,
    "A colorspace names no known colour space",
    "Reports a colorspace attribute whose value is not one of MaterialX's default colour spaces (lin_rec709, "
    "srgb_texture, acescg, lin_ap1, g22_ap1, g18_ap1, g22_rec709, g18_rec709, rec709_display, adobergb, "
    "lin_adobergb, srgb_displayp3, lin_displayp3, lin_srgb), \"none\", nor, when $OCIO names an OpenColorIO "
    "config (the one the evaluator converts with), one of that config's colour spaces, aliases or roles. "
    "Documents that name an OCIO configuration (cmsconfig) are not checked.",
    "A renderer that does not know the space either skips the conversion (wrong colours) or fails; the name "
    "is usually a misspelling or an OCIO name used without a configuration.",
    R"xml(<input name="file" type="filename" value="albedo.png" colorspace="sRGB"/>)xml",
    "Use one of the default names (srgb_texture for sRGB-encoded textures), set $OCIO to the config whose "
    "names the document uses, or declare cmsconfig.",
    check}};

}  // namespace
}  // namespace mxkit::lint
