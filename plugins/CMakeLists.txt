# Plugins libmxkit loads on demand. libmxkit_oiio: image files through OpenImageIO (lib/mxkit/image/image_io.h).
add_library(mxkit_oiio MODULE oiio/oiio_backend.cpp oiio/mipmapped_input.cpp)
target_link_libraries(mxkit_oiio PRIVATE mxkit::mxkit PkgConfig::OpenImageIO)
# libmxkit looks for it beside itself: the build tree's lib/ and <prefix>/lib.
set_target_properties(mxkit_oiio PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
install(TARGETS mxkit_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
