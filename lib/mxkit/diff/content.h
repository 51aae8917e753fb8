#pragma once
// What an element means, apart from how it is written: a key that two elements share when they differ only
// in formatting, attribute order, the order of named children, comments or the way a value is spaced.

#include <initializer_list>
#include <string>
#include <string_view>

#include "mxkit/model/element.h"

namespace mxkit::diff {

// The element's category, attributes (sorted, values with their separators normalised) and child elements
// (each keyed the same way, sorted), leaving out the attributes named in `ignore` on the element itself.
std::string contentKey(const Element& element, std::initializer_list<std::string_view> ignore = {});

// A value as MaterialX splits it, joined by single commas: "0.5, 0.5", "0.5 0.5" and "0.5,0.5" are one value.
std::string normalizedValue(std::string_view text);

}  // namespace mxkit::diff
