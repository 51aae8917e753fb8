// Image names from --name templates.
#include <doctest/doctest.h>

#include "mxkit/bake/naming.h"

using namespace mxkit::bake;

TEST_CASE("naming: templates expand their variables") {
    NameFields f{"M_wood", "base_color", "1001", "png"};
    CHECK(expandNameTemplate(defaultNameTemplate(false), f) == "M_wood_base_color.png");
    CHECK(expandNameTemplate(defaultNameTemplate(true), f) == "M_wood_base_color.1001.png");
    CHECK(expandNameTemplate("$INPUT-$MATERIAL_$UDIM.$EXT", f) == "base_color-M_wood_1001.png");
    CHECK(expandNameTemplate("cost$$_$INPUT.$EXT", f) == "cost$_base_color.png");
    f.udim = "<UDIM>";
    CHECK(expandNameTemplate("$MATERIAL.$UDIM.$EXT", f) == "M_wood.<UDIM>.png");
}

TEST_CASE("naming: bad templates are refused with a reason") {
    CHECK_FALSE(checkNameTemplate("$MATERIAL_$INPUT.$EXT", false));
    CHECK_FALSE(checkNameTemplate(defaultNameTemplate(true), true));
    auto unknown = checkNameTemplate("$MATERIAL_$SHADER.$EXT", false);
    REQUIRE(unknown);
    CHECK(unknown->find("$SHADER") != std::string::npos);
    auto noUdim = checkNameTemplate("$MATERIAL_$INPUT.$EXT", true);
    REQUIRE(noUdim);
    CHECK(noUdim->find("$UDIM") != std::string::npos);
    CHECK(checkNameTemplate("sub/$INPUT.$EXT", false));
    CHECK(checkNameTemplate("", false));
}
