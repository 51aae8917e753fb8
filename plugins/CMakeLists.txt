# Plugins libmxkit loads on demand. libmxkit_oiio: image files through OpenImageIO; libmxkit_png: PNG files
# through libpng alone, without OpenImageIO's load (lib/mxkit/image/image_io.h).
add_library(mxkit_oiio MODULE oiio/oiio_backend.cpp oiio/mipmapped_input.cpp)
target_link_libraries(mxkit_oiio PRIVATE mxkit::mxkit PkgConfig::OpenImageIO)
# libpng is what OpenImageIO's own PNG writer calls (a dependency of libopenimageio-dev).
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
add_library(mxkit_png MODULE png/png_writer.cpp)
target_link_libraries(mxkit_png PRIVATE mxkit::mxkit PkgConfig::PNG)
# libmxkit looks for them beside itself: the build tree's lib/ and <prefix>/lib.
set_target_properties(mxkit_oiio mxkit_png PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
install(TARGETS mxkit_oiio mxkit_png LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
