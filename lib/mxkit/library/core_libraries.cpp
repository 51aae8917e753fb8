#include "mxkit/library/core_libraries.h"

#include "mxkit/library/library.h"

namespace mxkit {

bool isCoreLibraryName(std::string_view folderName) {
    return folderName == "stdlib" || folderName == "pbrlib" || folderName == "bxdf";
}

bool isOfficialLibraryName(std::string_view folderName) {
    return isCoreLibraryName(folderName) || folderName == "cmlib" || folderName == "nprlib" || folderName == "lights" ||
           folderName == "targets";
}

bool isCoreLibraryFile(const std::filesystem::path& file) {
    std::filesystem::path folder = file.lexically_normal().parent_path();
    for (const std::filesystem::path& part : folder)
        if (isCoreLibraryName(part.string())) return true;
    return false;
}

bool isInCoreLibrary(const LibrarySet& set, const Element* element) {
    const LibraryFile* file = set.fileOf(element);
    if (!file) return false;
    if (file->root.empty()) return isCoreLibraryFile(file->path);
    std::filesystem::path root = file->root.lexically_normal();
    if (!root.has_filename()) root = root.parent_path();
    return isCoreLibraryFile(root.filename() / file->path.lexically_normal().lexically_relative(root));
}

}  // namespace mxkit
