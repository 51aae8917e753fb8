#include "mxkit/image/image_io.h"

#include "mxkit/archive/file_tree.h"
#include "mxkit/platform/code_location.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <thread>
#include <unistd.h>

namespace mxkit::image {
namespace {

template <class Table>
struct Loaded {
    const Table* backend = nullptr;
    std::string error;
};

// The plugins live in the library folder: beside libmxkit (the build tree's lib/, or <prefix>/lib), which is
// beside the tools' folder; `override` (an environment variable) names another file.
std::filesystem::path pluginPath(const char* file, const char* override) {
    if (const char* over = std::getenv(override); over && *over) return over;
    if (const CodeLocation& code = codeLocation(); !code.file.empty()) return installedLibraryFolder(code) / file;
    return file;
}

// Opens the plugin and asks its entry point for its function table; the handle stays open for the life of
// the process.
template <class Table>
void load(Loaded<Table>& result, const char* file, const char* override, const char* entryName, const char* what) {
    std::filesystem::path path = pluginPath(file, override);
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* e = dlerror();
        result.error = std::string("cannot load the ") + what + " '" + path.string() + "': " + (e ? e : "unknown error");
        return;
    }
    using Entry = const Table* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, entryName));
    if (!entry) {
        result.error = "'" + path.string() + "' is not mxkit's " + what + " (no " + entryName + ")";
        return;
    }
    result.backend = entry();
}

// Never destroyed: a load in progress at exit (BackgroundLoad) still writes it.
Loaded<Backend>& loadState() {
    static Loaded<Backend>* state = new Loaded<Backend>;
    return *state;
}

const Loaded<Backend>& loaded() {
    static std::once_flag once;
    Loaded<Backend>& result = loadState();
    std::call_once(once, [&result] { load(result, "libmxkit_oiio.so", "MXKIT_IMAGE_PLUGIN", "mxkit_image_backend_v5", "image plugin"); });
    return result;
}

const Loaded<PngBackend>& loadedPng() {
    static std::once_flag once;
    static Loaded<PngBackend>* result = new Loaded<PngBackend>;
    std::call_once(once, [] { load(*result, "libmxkit_png.so", "MXKIT_PNG_PLUGIN", "mxkit_png_backend_v1", "PNG plugin"); });
    return *result;
}

std::thread*& backgroundLoader() {
    static std::thread* loader = nullptr;
    return loader;
}

std::mutex& backgroundLoaderMutex() {
    static std::mutex* mutex = new std::mutex;  // never destroyed: an exit handler may still lock it
    return *mutex;
}

void joinBackgroundLoader() {
    std::lock_guard<std::mutex> lock(backgroundLoaderMutex());
    if (std::thread* t = backgroundLoader(); t && t->joinable()) t->join();
}

// Images inside archives ("pkg.zip!/mylib/resources/wood.png", archive/file_tree.h) are given to
// OpenImageIO as files: each entry is written once, when first opened, to a private folder (made by mkdtemp,
// mode 0700, under $TMPDIR) that is removed when the process exits. Not an in-memory IOProxy: the texture
// system closes and reopens files on any thread to stay within its budget of open files, and a proxy would
// have to serve every reopen and outlive the cache, which ImageCache gives no way to own; and not every
// format plugin reads through a proxy. A file works for every format, MIP levels and tiles read on demand
// as for any texture.
class ArchiveImages {
public:
    ~ArchiveImages() {
        if (folder_.empty()) return;
        std::error_code ec;
        std::filesystem::remove_all(folder_, ec);
    }
    // The file standing for `path`: the path itself, or for an archive's entry its extracted copy. Nothing,
    // with `error` set, when the entry cannot be read or written.
    std::optional<std::filesystem::path> local(const std::filesystem::path& path, std::string& error) {
        if (path.native().find('!') == std::string::npos || !splitArchiveMemberPath(path)) return path;
        std::lock_guard<std::mutex> lock(mutex_);
        if (auto known = copies_.find(path.native()); known != copies_.end()) return known->second;
        std::optional<std::string> bytes = readArchiveMember(path, &error);
        if (!bytes) return std::nullopt;
        if (folder_.empty()) {
            std::error_code ec;
            std::string pattern = (std::filesystem::temp_directory_path(ec) / "mxkit-images-XXXXXX").string();
            if (ec || !::mkdtemp(pattern.data())) {
                error = "cannot make a folder for the images of archives: " + std::string(std::strerror(errno));
                return std::nullopt;
            }
            folder_ = pattern;
        }
        // Numbered, the extension kept last: OpenImageIO picks the format by it.
        std::filesystem::path copy = folder_ / (std::to_string(copies_.size()) + path.extension().string());
        std::ofstream out(copy, std::ios::binary);
        if (!out.write(bytes->data(), static_cast<std::streamsize>(bytes->size())) || !out.flush()) {
            error = "cannot write '" + copy.string() + "'";
            return std::nullopt;
        }
        return copies_[path.native()] = copy;
    }

private:
    std::mutex mutex_;
    std::filesystem::path folder_;
    std::map<std::string, std::filesystem::path> copies_;
};

ArchiveImages& archiveImages() {
    static ArchiveImages images;
    return images;
}

// A message about the copy of an archive's entry names the entry.
std::string named(std::string message, const std::filesystem::path& copy, const std::filesystem::path& path) {
    if (copy == path) return message;
    for (std::size_t at; (at = message.find(copy.string())) != std::string::npos;) message.replace(at, copy.string().size(), path.string());
    return message;
}

}  // namespace

void BackgroundLoad::start() {
    static std::once_flag started;
    std::call_once(started, [] {
        std::lock_guard<std::mutex> lock(backgroundLoaderMutex());
        backgroundLoader() = new std::thread([] { loaded(); });
        // Only for a process that leaves through std::exit with the object still alive; see the header.
        std::atexit(joinBackgroundLoader);
    });
}

BackgroundLoad::~BackgroundLoad() { joinBackgroundLoader(); }

bool available(std::string* why) {
    const auto& l = loaded();
    if (!l.backend && why) *why = l.error;
    return l.backend != nullptr;
}

ReadResult readImage(const std::filesystem::path& path, const std::string& layer) {
    const auto& l = loaded();
    if (!l.backend) return ReadResult{std::nullopt, l.error};
    std::string error;
    std::optional<std::filesystem::path> file = archiveImages().local(path, error);
    if (!file) return ReadResult{std::nullopt, error};
    ReadResult read = l.backend->read(*file, layer);
    read.error = named(std::move(read.error), *file, path);
    return read;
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

namespace {
// Whether a format name ("png") or a file name ("x.png") means PNG, which libmxkit_png writes.
bool isPng(const std::string& formatOrFile) {
    auto lower = [](std::string s) {
        for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return s;
    };
    const std::string name = lower(formatOrFile);
    return name == "png" || lower(std::filesystem::path(formatOrFile).extension().string()) == ".png";
}
}  // namespace

void quantize(const float* values, std::size_t count, PixelDepth depth, void* codes) {
    // Clamped first, so that the conversion to an integer is defined for any value (NaN gives 0), and
    // written as plain loops that the compiler turns into vector code.
    if (depth == PixelDepth::UInt16) {
        auto* out = static_cast<std::uint16_t*>(codes);
        for (std::size_t i = 0; i < count; ++i) {
            const float v = std::min(std::max(0.0f, values[i] * 65535.0f + 0.5f), 65535.0f);
            out[i] = static_cast<std::uint16_t>(static_cast<int>(v));
        }
    } else {
        auto* out = static_cast<std::uint8_t*>(codes);
        for (std::size_t i = 0; i < count; ++i) {
            const float v = std::min(std::max(0.0f, values[i] * 255.0f + 0.5f), 255.0f);
            out[i] = static_cast<std::uint8_t>(static_cast<int>(v));
        }
    }
}

std::unique_ptr<ImageWriter> openImageWriter(const std::filesystem::path& path, const WriteSpec& spec, std::string& error) {
    if (std::string tooLarge = checkImageSize(spec.width, spec.height, spec.channels); !tooLarge.empty()) {
        error = tooLarge;
        return nullptr;
    }
    std::random_device rd;
    std::filesystem::path dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    // Keep the extension last: the plugin picks the format from it.
    std::filesystem::path temporary =
        dir / ("." + path.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(rd()) +
               path.extension().string());
    if (!writesThroughImagePlugin(spec.format.empty() ? path.string() : spec.format)) {
        const auto& png = loadedPng();
        if (!png.backend) {
            error = png.error;
            return nullptr;
        }
        return png.backend->openWriter(path, temporary, spec, error);
    }
    const auto& l = loaded();
    if (!l.backend) {
        error = l.error;
        return nullptr;
    }
    return l.backend->openWriter(path, temporary, spec, error);
}

bool writesThroughImagePlugin(const std::string& formatOrFile) { return !isPng(formatOrFile); }

bool supportsTiles(const std::string& formatOrFile) {
    if (!writesThroughImagePlugin(formatOrFile)) return false;  // PNG stores scanlines
    const auto& l = loaded();
    return l.backend && l.backend->supportsTiles(formatOrFile);
}

}  // namespace mxkit::image

namespace mxkit::image {

TextureOpenResult openTexture(const std::filesystem::path& path, const std::string& layer) {
    const auto& l = loaded();
    if (!l.backend) return TextureOpenResult{nullptr, l.error};
    std::string error;
    std::optional<std::filesystem::path> file = archiveImages().local(path, error);
    if (!file) return TextureOpenResult{nullptr, error};
    TextureOpenResult opened = l.backend->openTexture(*file, layer);
    opened.error = named(std::move(opened.error), *file, path);
    return opened;
}

ColorProcessorResult colorProcessor(const std::string& source, const std::string& target) {
    const auto& l = loaded();
    if (!l.backend)
        return ColorProcessorResult{nullptr, "no colour configuration for '" + source + "' to '" + target + "': " + l.error};
    return l.backend->colorProcessor(source, target);
}

ConfigColorSpace findConfigColorSpace(const std::string& name) {
    const char* ocio = std::getenv("OCIO");
    if (!ocio || !*ocio) return {};
    const auto& l = loaded();
    if (!l.backend) return ConfigColorSpace{false, {}, l.error};
    return l.backend->findConfigColorSpace(name);
}

}  // namespace mxkit::image

namespace mxkit::image {

ReadResult readThumbnail(const std::filesystem::path& path, int maxSide) {
    const auto& l = loaded();
    if (!l.backend) return ReadResult{std::nullopt, l.error};
    return l.backend->thumbnail(path, maxSide);
}

SheetResult writeContactSheet(const ContactSheet& sheet, const std::filesystem::path& file) {
    const auto& l = loaded();
    if (!l.backend) return SheetResult{l.error, false};
    return l.backend->contactSheet(sheet, file);
}

}  // namespace mxkit::image
