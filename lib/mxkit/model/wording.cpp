#include "mxkit/model/wording.h"

namespace mxkit {

std::string withArticle(std::string_view word) {
    const char first = word.empty() ? ' ' : static_cast<char>(word[0] | 0x20);
    const bool vowel = first == 'a' || first == 'e' || first == 'i' || first == 'o';
    return (vowel ? "an " : "a ") + std::string(word);
}

}  // namespace mxkit
