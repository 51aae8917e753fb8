#include <cstdio>

#include "mxkit/io/reader.h"
#include "mxkit/version.h"

int main() {
    mxkit::ReadResult r = mxkit::readDocumentFromString("<materialx version=\"1.39\"/>", "inline.mtlx");
    if (!r.document) return 1;
    std::printf("consumer linked mxkit %s, read version %s\n", MXKIT_VERSION, std::string(r.document->version()).c_str());
    return 0;
}
