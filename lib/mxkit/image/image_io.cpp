#include "mxkit/image/image_io.h"

#include <cstdlib>
#include <dlfcn.h>
#include <mutex>
#include <random>
#include <unistd.h>

namespace mxkit::image {
namespace {

struct Loaded {
    const Backend* backend = nullptr;
    std::string error;
};

// The plugin lives beside libmxkit (the build tree's lib/, or <prefix>/lib); MXKIT_IMAGE_PLUGIN overrides.
std::filesystem::path pluginPath() {
    if (const char* over = std::getenv("MXKIT_IMAGE_PLUGIN"); over && *over) return over;
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&pluginPath), &info) && info.dli_fname)
        return std::filesystem::path(info.dli_fname).parent_path() / "libmxkit_oiio.so";
    return "libmxkit_oiio.so";
}

const Loaded& loaded() {
    static Loaded result;
    static std::once_flag once;
    std::call_once(once, [] {
        std::filesystem::path path = pluginPath();
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* e = dlerror();
            result.error = "cannot load the image plugin '" + path.string() + "': " + (e ? e : "unknown error");
            return;
        }
        using Entry = const Backend* (*)();
        auto entry = reinterpret_cast<Entry>(dlsym(handle, "mxkit_image_backend_v3"));
        if (!entry) {
            result.error = "'" + path.string() + "' is not mxkit's image plugin (no mxkit_image_backend_v3)";
            return;
        }
        result.backend = entry();  // the handle stays open for the life of the process
    });
    return result;
}

}  // namespace

bool available(std::string* why) {
    const Loaded& l = loaded();
    if (!l.backend && why) *why = l.error;
    return l.backend != nullptr;
}

ReadResult readImage(const std::filesystem::path& path, const std::string& layer) {
    const Loaded& l = loaded();
    if (!l.backend) return ReadResult{std::nullopt, l.error};
    return l.backend->read(path, layer);
}

std::string checkImageSize(std::int64_t width, std::int64_t height, std::int64_t channels) {
    std::string size = std::to_string(width) + " x " + std::to_string(height);
    if (width <= 0 || height <= 0 || channels <= 0)
        return "the image size " + size + " (" + std::to_string(channels) + " channels) has no pixels";
    if (width > kMaxImageSide || height > kMaxImageSide)
        return "the image is " + size + ", over mxkit's limit of " + std::to_string(kMaxImageSide) + " texels a side";
    if (width * height > kMaxImageTexels)
        return "the image is " + size + " (" + std::to_string(width * height) + " texels), over mxkit's limit of " +
               std::to_string(kMaxImageTexels) + " texels";
    if (width * height * channels > kMaxImageValues)
        return "the image is " + size + " with " + std::to_string(channels) + " channels, over mxkit's limit of " +
               std::to_string(kMaxImageValues) + " values";
    return {};
}

std::unique_ptr<ImageWriter> openImageWriter(const std::filesystem::path& path, const WriteSpec& spec, std::string& error) {
    if (std::string tooLarge = checkImageSize(spec.width, spec.height, spec.channels); !tooLarge.empty()) {
        error = tooLarge;
        return nullptr;
    }
    const Loaded& l = loaded();
    if (!l.backend) {
        error = l.error;
        return nullptr;
    }
    std::random_device rd;
    std::filesystem::path dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    // Keep the extension last: the plugin picks the format from it.
    std::filesystem::path temporary =
        dir / ("." + path.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(rd()) +
               path.extension().string());
    return l.backend->openWriter(path, temporary, spec, error);
}

bool supportsTiles(const std::string& formatOrFile) {
    const Loaded& l = loaded();
    return l.backend && l.backend->supportsTiles(formatOrFile);
}

}  // namespace mxkit::image

namespace mxkit::image {

TextureOpenResult openTexture(const std::filesystem::path& path, const std::string& layer) {
    const Loaded& l = loaded();
    if (!l.backend) return TextureOpenResult{nullptr, l.error};
    return l.backend->openTexture(path, layer);
}

ColorProcessorResult colorProcessor(const std::string& source, const std::string& target) {
    const Loaded& l = loaded();
    if (!l.backend)
        return ColorProcessorResult{nullptr, "no colour configuration for '" + source + "' to '" + target + "': " + l.error};
    return l.backend->colorProcessor(source, target);
}

}  // namespace mxkit::image

namespace mxkit::image {

ReadResult readThumbnail(const std::filesystem::path& path, int maxSide) {
    const Loaded& l = loaded();
    if (!l.backend) return ReadResult{std::nullopt, l.error};
    return l.backend->thumbnail(path, maxSide);
}

SheetResult writeContactSheet(const ContactSheet& sheet, const std::filesystem::path& file) {
    const Loaded& l = loaded();
    if (!l.backend) return SheetResult{l.error, false};
    return l.backend->contactSheet(sheet, file);
}

}  // namespace mxkit::image
