#pragma once
// SHA-256, for the checksums of a package's manifest, computed by OpenSSL's libcrypto (EVP): a maintained,
// tested implementation with the processor's SHA extensions where it has them.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace mxkit {

class Sha256 {
public:
    Sha256();
    ~Sha256();
    Sha256(Sha256&&) noexcept;
    Sha256& operator=(Sha256&&) noexcept;
    void update(const void* data, std::size_t size);
    void update(std::string_view text) { update(text.data(), text.size()); }
    // The digest of everything given; the object is spent afterwards.
    std::array<std::uint8_t, 32> finish();
    // The same as lower-case hexadecimal.
    std::string finishHex();

private:
    struct State;
    std::unique_ptr<State> state_;
};

// Lower-case hexadecimal digest of a text, and of a file's contents (nothing when it cannot be read).
std::string sha256Hex(std::string_view text);
std::optional<std::string> sha256HexOfFile(const std::filesystem::path& file);

}  // namespace mxkit
