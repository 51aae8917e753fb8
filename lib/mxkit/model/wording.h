#pragma once
// Small pieces of English that messages are built from.

#include <string>
#include <string_view>

namespace mxkit {

// A type or category name with its indefinite article: "a float", "an integer", "an image". By the first
// letter: a, e, i, o take "an"; u (uniform, unifiednoise) and consonants take "a".
std::string withArticle(std::string_view word);

}  // namespace mxkit
