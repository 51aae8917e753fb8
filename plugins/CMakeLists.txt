# Plugins libmxkit loads on demand. libmxkit_oiio: image files through OpenImageIO (lib/mxkit/image/image_io.h).
add_library(mxkit_oiio MODULE oiio/oiio_backend.cpp oiio/mipmapped_input.cpp)
# Its own copy of the few internals it calls (lib/CMakeLists.txt, mxkit_core_archive); it loads no libmxkit.
target_link_libraries(mxkit_oiio PRIVATE mxkit_core_archive PkgConfig::OpenImageIO)
target_link_options(mxkit_oiio PRIVATE LINKER:--gc-sections "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/oiio.map")
set_property(TARGET mxkit_oiio APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oiio.map)
set_target_properties(mxkit_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# mxkit looks for it in the library folder, beside libmxkit and beside the tools' folder: the build tree's
# lib/ and <prefix>/lib (lib/mxkit/platform/code_location.h).
set_target_properties(mxkit_oiio PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
install(TARGETS mxkit_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
