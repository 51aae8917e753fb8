# Plugins libmxkit loads on demand. libmxkit_oiio: image files through OpenImageIO; libmxkit_png: PNG files
# through libpng alone, without OpenImageIO's load (lib/mxkit/image/image_io.h).
add_library(mxkit_oiio MODULE oiio/oiio_backend.cpp oiio/mipmapped_input.cpp)
# Its own copy of the few internals it calls (lib/CMakeLists.txt, mxkit_core_archive); it loads no libmxkit.
target_link_libraries(mxkit_oiio PRIVATE mxkit_core_archive PkgConfig::OpenImageIO)
# libpng is what OpenImageIO's own PNG writer calls (a dependency of libopenimageio-dev).
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
add_library(mxkit_png MODULE png/png_writer.cpp)
target_link_libraries(mxkit_png PRIVATE mxkit_core_archive PkgConfig::PNG)
# Each exports its entry point only (oiio.map, png.map).
foreach(plugin oiio png)
  target_link_options(mxkit_${plugin} PRIVATE LINKER:--gc-sections "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/${plugin}.map")
  set_property(TARGET mxkit_${plugin} APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${plugin}.map)
endforeach()
# mxkit looks for them in the library folder, beside libmxkit and beside the tools' folder: the build tree's
# lib/ and <prefix>/lib (lib/mxkit/platform/code_location.h).
set_target_properties(mxkit_oiio mxkit_png PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
install(TARGETS mxkit_oiio mxkit_png LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
