// SHA-256 against the FIPS 180-2 example vectors.
#include <doctest/doctest.h>

#include <string>

#include "flatten_helpers.h"
#include "mxkit/archive/sha256.h"

using namespace mxkit;
namespace fs = std::filesystem;

TEST_CASE("sha256: FIPS 180 example vectors") {
    CHECK(sha256Hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    CHECK(sha256Hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    CHECK(sha256Hex(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("sha256: fed in pieces of every size, the digest is the same") {
    std::string text(1000, 'x');
    for (std::size_t i = 0; i < text.size(); ++i) text[i] = static_cast<char>('a' + i % 26);
    std::string whole = sha256Hex(text);
    for (std::size_t piece : {1u, 3u, 55u, 56u, 63u, 64u, 65u, 127u}) {
        Sha256 h;
        for (std::size_t at = 0; at < text.size(); at += piece) h.update(text.substr(at, piece));
        std::array<std::uint8_t, 32> digest = h.finish();
        char hex[65];
        for (int i = 0; i < 32; ++i) std::snprintf(hex + 2 * i, 3, "%02x", digest[static_cast<std::size_t>(i)]);
        CHECK_MESSAGE(std::string(hex) == whole, "pieces of " << piece);
    }
}

TEST_CASE("sha256: of a file equals that of its contents - an unreadable file has none") {
    flattentest::TempTree tree;
    fs::path f = tree.write("a.bin", std::string(70000, 'q'));
    CHECK(sha256HexOfFile(f) == sha256Hex(std::string(70000, 'q')));
    CHECK_FALSE(sha256HexOfFile(tree / "absent.bin"));
}
