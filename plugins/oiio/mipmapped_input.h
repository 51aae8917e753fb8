#pragma once
// An image file without MIP levels, shown to OpenImageIO's texture cache as a tiled, MIP-mapped texture.
//
// Left to itself, the cache makes the missing levels (`automip`) by interpolating each coarse tile from the
// level above it, recursively, with every level's tiles passing through the cache in float; and it cuts a
// scanline file into tiles by reading it through its reader, which for some formats holds a decoded copy of
// the whole image. A 4096² file then costs 70 to 150 MB to bake from, whatever the cache's limit.
//
// This reader gives the cache the same texture for a few MB: tiles of the full-resolution level come from a
// band of the file's rows (64 at a time, in the file's own pixel type); a coarser level is made when the
// cache first asks for one of its tiles, in one pass down the file's rows that averages 2 x 2 texels level
// by level (an odd last row or column is averaged into the one before it) and keeps only the levels from the
// one asked for to the coarsest not made yet, in the file's pixel type. Levels finer than any asked for are
// never kept. The cache's limit (max_memory_MB) then bounds the rest.

#include <OpenImageIO/imageio.h>

#include <string>

namespace mxkit::oiio {

// Whether `in`'s subimage is one this reader serves: a 2D image without MIP levels and a data window at
// the origin equal to the display window. Others are read by OpenImageIO's own readers as they are.
bool wantsMipLevels(OIIO::ImageInput& in, int subimage);

// The creator to hand ImageCache::add_file for such a file: the reader opens the file it is given.
OIIO::ImageInput* createMipMappedInput();

}  // namespace mxkit::oiio
