// Fuzz target: bytes -> document (readDocumentFromString). Whatever reads must also write and read back:
// the writer's output of any document the reader accepts is itself a readable document.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string_view>

#include "mxkit/io/reader.h"
#include "mxkit/io/writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    mxkit::ReadResult read = mxkit::readDocumentFromString(text, "fuzz.mtlx");
    if (!read.document) return 0;
    std::string written = mxkit::writeDocumentToString(*read.document).text;
    mxkit::ReadResult again = mxkit::readDocumentFromString(written, "rewritten.mtlx");
    if (!again.document) {
        std::fprintf(stderr, "the writer's output does not read back:\n%s\n", written.c_str());
        std::abort();
    }
    return 0;
}
