# The mxkit shared library: every layer of the toolchain (model, io, resolve, library, ...).
file(GLOB_RECURSE MXKIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mxkit/*.cpp)
file(GLOB_RECURSE MXKIT_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mxkit/*.h)

configure_file(mxkit/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/mxkit/version.h @ONLY)

add_library(mxkit SHARED ${MXKIT_SOURCES})
add_library(mxkit::mxkit ALIAS mxkit)
target_include_directories(mxkit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Archives (.zip/.mtlz packages) through libzip, checksums through OpenSSL's libcrypto: both by pkg-config, as
# Debian ships them (libzip-dev, libssl-dev).
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET GLOBAL libzip)  # GLOBAL: the tests craft hostile archives with it
pkg_check_modules(LIBCRYPTO REQUIRED IMPORTED_TARGET libcrypto)
# Meshes to bake onto (lib/mxkit/mesh): OBJ through tinyobjloader's library, glTF through tinygltf's header,
# whose implementation lib/mxkit/mesh/gltf_reader.cpp compiles without image decoding (so only the include
# folder is taken, not Debian's prebuilt libtinygltf).
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
target_include_directories(mxkit SYSTEM PRIVATE $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(mxkit PRIVATE pugixml::pugixml fmt::fmt nlohmann_json::nlohmann_json PkgConfig::LIBZIP
                      PkgConfig::LIBCRYPTO tinyobjloader::tinyobjloader ${CMAKE_DL_LIBS})
set_target_properties(mxkit PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET default)
# Only namespace mxkit is exported: the fmt, nlohmann::json and standard-library code compiled into the
# library stays local to it (cmake/mxkit.map says why; tests/cli/test_exported_symbols.sh checks it).
target_link_options(mxkit PRIVATE "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/mxkit.map")
set_property(TARGET mxkit APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/mxkit.map)
# Where libmxkit finds the embedded libraries: from an installed libmxkit the relative path to
# share/mxkit/libraries; from the build tree the source tree's libraries/ (default_libraries.h).
file(RELATIVE_PATH MXKIT_LIBDIR_TO_LIBRARIES "/prefix/${CMAKE_INSTALL_LIBDIR}" "/prefix/${CMAKE_INSTALL_DATADIR}/mxkit/libraries")
target_compile_definitions(mxkit PRIVATE
  MXKIT_LIBDIR_TO_LIBRARIES="${MXKIT_LIBDIR_TO_LIBRARIES}"
  MXKIT_SOURCE_LIBRARIES_DIR="${PROJECT_SOURCE_DIR}/libraries"
  MXKIT_BUILD_DIR="${PROJECT_BINARY_DIR}")

install(TARGETS mxkit EXPORT mxkitTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
include(mxkitPublicHeaders)
mxkit_public_header_roots(MXKIT_PUBLIC_HEADER_ROOTS)
mxkit_header_closure(MXKIT_INSTALLED_HEADERS ${CMAKE_CURRENT_SOURCE_DIR} ${MXKIT_PUBLIC_HEADER_ROOTS})
foreach(header IN LISTS MXKIT_INSTALLED_HEADERS)
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${folder})
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/mxkit/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mxkit)

# Native CPU kernels live beside the embedded libraries' cpu implementation files, as the seed's layout asks.
file(GLOB_RECURSE MXKIT_CPU_KERNELS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/libraries/*/cpu/*.cpp)
target_sources(mxkit PRIVATE ${MXKIT_CPU_KERNELS})
# Kernels are the evaluator's inner loops (components outside, lanes inside, a lane count known only at run
# time); -O2's cheap vectoriser leaves such loops scalar, so they are built at -O3 whatever the build type.
# -fno-trapping-math lets floor() and compare-and-select vectorise (no kernel reads floating-point exception
# flags; the values computed are the same). Loops compiled for wider instruction sets at run time
# (eval/simd.h) must round as the baseline does: -ffp-contract=off keeps a multiply and an add from being
# fused into an FMA, which the x86-64 baseline never has (so it changes nothing there).
set_source_files_properties(${MXKIT_CPU_KERNELS} PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math;-ffp-contract=off")
