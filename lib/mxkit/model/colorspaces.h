#pragma once
// The names of MaterialX's default colour spaces: the specification's list, cmlib's rec709_display and the
// aliases (lin_ap1 = acescg, lin_srgb = lin_rec709). The model layer holds the names so that checks (lint)
// need not depend on the evaluator; eval/colorspace.h gives each of them its transform.

#include <string_view>
#include <vector>

namespace mxkit {

inline constexpr std::string_view kStandardColorSpaces[] = {
    "lin_rec709", "lin_srgb",  "srgb_texture", "g22_rec709", "g18_rec709",   "rec709_display", "acescg",
    "lin_ap1",    "g22_ap1",   "g18_ap1",      "adobergb",   "lin_adobergb", "srgb_displayp3", "lin_displayp3",
};

inline bool isStandardColorSpace(std::string_view name) {
    for (std::string_view s : kStandardColorSpaces)
        if (s == name) return true;
    return false;
}

// "none" (and no colour space at all) means "no colour management": always valid.
inline bool isUnmanagedColorSpace(std::string_view name) { return name.empty() || name == "none"; }

}  // namespace mxkit
