#pragma once
// SHA-256 (FIPS 180-4), for the checksums of a package's manifest. Written here rather than taken from a
// crypto library: the project's dependencies are fixed, and a manifest needs only the digest.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace mxkit {

class Sha256 {
public:
    Sha256();
    void update(const void* data, std::size_t size);
    void update(std::string_view text) { update(text.data(), text.size()); }
    // The digest of everything given; the object is spent afterwards.
    std::array<std::uint8_t, 32> finish();

private:
    void block(const std::uint8_t* p);
    std::array<std::uint32_t, 8> state_;
    std::array<std::uint8_t, 64> buffer_{};
    std::size_t buffered_ = 0;
    std::uint64_t totalBytes_ = 0;
};

// Lower-case hexadecimal digest of a text, and of a file's contents (nothing when it cannot be read).
std::string sha256Hex(std::string_view text);
std::optional<std::string> sha256HexOfFile(const std::filesystem::path& file);

}  // namespace mxkit
