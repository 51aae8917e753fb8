#include "mxkit/platform/code_location.h"

#include <dlfcn.h>
#include <link.h>
#include <system_error>

namespace mxkit {

const CodeLocation& codeLocation() {
    static const CodeLocation location = [] {
        CodeLocation where;
        Dl_info info{};
        link_map* object = nullptr;
        if (::dladdr1(reinterpret_cast<void*>(&codeLocation), &info, reinterpret_cast<void**>(&object),
                      RTLD_DL_LINKMAP) == 0 || !object)
            return where;
        std::error_code ec;
        // The executable's entry has no name; dladdr would give argv[0] instead, which is relative (or a bare
        // name found on PATH) and says nothing of where the file is.
        where.program = !object->l_name || !*object->l_name;
        std::filesystem::path file = where.program ? std::filesystem::read_symlink("/proc/self/exe", ec)
                                                   : std::filesystem::path(object->l_name);
        if (ec || file.empty()) return CodeLocation{};
        where.file = std::filesystem::weakly_canonical(file, ec);
        if (ec) where.file = file;
        return where;
    }();
    return location;
}

std::filesystem::path installedLibraryFolder(const CodeLocation& location) {
    std::filesystem::path folder = location.file.parent_path();
    if (!location.program) return folder;
    // A program of the build tree (tools, tests, benchmarks, in folders of their own) finds the build's
    // lib/, whatever the install's library folder is called (lib/x86_64-linux-gnu with prefix /usr).
    const std::filesystem::path build(MXKIT_BUILD_DIR);
    const std::filesystem::path inBuild = location.file.lexically_relative(build);
    if (!inBuild.empty() && *inBuild.begin() != "..") return build / "lib";
    // MXKIT_BINDIR_TO_LIBDIR: the path from the tools' folder to the library folder, worked out by CMake from
    // the install directories ("../lib").
    return (folder / MXKIT_BINDIR_TO_LIBDIR).lexically_normal();
}

}  // namespace mxkit
