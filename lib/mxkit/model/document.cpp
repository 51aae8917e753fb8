#include "mxkit/model/document.h"

namespace mxkit {

const std::string& Document::path() const {
    static const std::string empty;
    return file ? *file : empty;
}

}  // namespace mxkit
