// Writes the texture files bench/texture_memory.sh measures, from one source image, with OpenImageIO
// directly (the tools reach it only through the image plugin, which writes no MIP levels):
//
//   mxkit_bench_texture_file exr IN OUT   a tiled (64 x 64) half-float OpenEXR without MIP levels
//   mxkit_bench_texture_file tx IN OUT    a tiled, MIP-mapped texture as OpenImageIO's maketx makes it
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    if (argc != 4 || (std::string(argv[1]) != "exr" && std::string(argv[1]) != "tx")) {
        std::fprintf(stderr, "usage: %s exr|tx IN OUT\n", argv[0]);
        return 2;
    }
    const std::string kind = argv[1], in = argv[2], out = argv[3];
    OIIO::ImageBuf source(in);
    if (!source.read()) {
        std::fprintf(stderr, "%s: %s\n", in.c_str(), source.geterror().c_str());
        return 1;
    }
    bool ok = false;
    if (kind == "exr") {
        OIIO::ImageBuf tiled = source;
        tiled.set_write_format(OIIO::TypeDesc::HALF);
        tiled.set_write_tiles(64, 64);
        ok = tiled.write(out, OIIO::TypeUnknown, "openexr");
        if (!ok) std::fprintf(stderr, "%s: %s\n", out.c_str(), tiled.geterror().c_str());
    } else {
        OIIO::ImageSpec config;
        config.tile_width = config.tile_height = 64;
        ok = OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, source, out, config);
        if (!ok) std::fprintf(stderr, "%s: %s\n", out.c_str(), OIIO::geterror().c_str());
    }
    return ok ? 0 : 1;
}
