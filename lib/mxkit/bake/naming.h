#pragma once
// Names of baked image files, from a template (--name).
//
// Variables: $MATERIAL (the material's name; the shader's for a shader bake), $INPUT (the shader input),
// $UDIM (the tile number; "<UDIM>" in the baked document), $EXT (the format's extension). "$$" is a
// literal '$'. The default is "$MATERIAL_$INPUT.$EXT", and "$MATERIAL_$INPUT.$UDIM.$EXT" for a UDIM bake.

#include <optional>
#include <string>
#include <string_view>

namespace mxkit::bake {

struct NameFields {
    std::string material, input, udim, ext;
};

std::string defaultNameTemplate(bool tiled);

// Checks a template: known variables only, $UDIM present when `tiled`; the message when it is not fine.
std::optional<std::string> checkNameTemplate(std::string_view nameTemplate, bool tiled);

// The file name a template gives (the template must have passed checkNameTemplate).
std::string expandNameTemplate(std::string_view nameTemplate, const NameFields& fields);

}  // namespace mxkit::bake
