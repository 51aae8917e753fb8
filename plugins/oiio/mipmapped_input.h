#pragma once
// An image file without MIP levels, shown to OpenImageIO's texture cache as a tiled, MIP-mapped texture.
//
// Left to itself, the cache makes the missing levels (`automip`) by interpolating each coarse tile from the
// level above it, recursively, with every level's tiles passing through the cache in float; and it cuts a
// scanline file into tiles by reading it through its reader, which for some formats holds a decoded copy of
// the whole image. A 4096² file then costs 70 to 150 MB to bake from, whatever the cache's limit.
//
// This reader gives the cache the same texture for a few MB. Each level averages 2 x 2 texels of the one
// above (an odd last row or column averaged into the one before it). Tiles of the full-resolution level
// come from a band of the file's rows (64 at a time, in the file's own pixel type). Levels 3 and coarser,
// at most 1/48 of the file together, are made whole in one pass down the file's rows when the cache first
// asks for one of their tiles, and kept in the file's pixel type. Levels 1 and 2, a quarter and a sixteenth
// of the file, are made a tile at a time from the block of full-resolution rows the tile averages (128 or
// 256 of them, shared by the tiles of one row). The cache's limit (max_memory_MB) then bounds the rest.

#include <OpenImageIO/imageio.h>

#include <string>

namespace mxkit::oiio {

// What every reader of the plugin opens a file with: its stored values, alpha not multiplied into colour.
// OpenImageIO would associate a PNG's (or an unassociated TIFF's) alpha on reading; MaterialX's renderers
// sample the stored values (stb_image and the GL upload do not multiply), and the last of two or four
// channels is often data (a vector2's y) rather than coverage. mxbake writes PNGs the same way.
const OIIO::ImageSpec& straightAlpha();

// Whether `in`'s subimage is one this reader serves: a 2D image without MIP levels and a data window at
// the origin equal to the display window. Others are read by OpenImageIO's own readers as they are.
bool wantsMipLevels(OIIO::ImageInput& in, int subimage);

// The creator to hand ImageCache::add_file for such a file: the reader opens the file it is given.
OIIO::ImageInput* createMipMappedInput();

}  // namespace mxkit::oiio
