#include "mxkit/flatten/core_library.h"

namespace mxkit {

bool isCoreLibraryName(std::string_view folderName) {
    return folderName == "stdlib" || folderName == "pbrlib" || folderName == "bxdf";
}

bool isCoreLibraryFile(const std::filesystem::path& file) {
    std::filesystem::path folder = file.lexically_normal().parent_path();
    for (const std::filesystem::path& part : folder)
        if (isCoreLibraryName(part.string())) return true;
    return false;
}

}  // namespace mxkit
