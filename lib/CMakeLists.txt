# The mxkit library: every layer of the toolchain (model, io, resolve, library, ...).
file(GLOB_RECURSE MXKIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mxkit/*.cpp)
file(GLOB_RECURSE MXKIT_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mxkit/*.h)

configure_file(mxkit/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/mxkit/version.h @ONLY)

# The code is compiled once, into the object library mxkit_core, and linked twice: into libmxkit, the shared
# library a studio's program links, which exports the public API only (docs/api.md, "Exported symbols");
# and into mxkit's own tools, tests and benchmarks, which call the internals (lint rules, the evaluator's
# compiler, the reader) that libmxkit keeps hidden. Linked, not archived: the lint rules and kernels
# register themselves from static objects nothing refers to, which a static archive would leave out.
add_library(mxkit_core OBJECT ${MXKIT_SOURCES})
target_include_directories(mxkit_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Hidden unless marked MXKIT_API (mxkit/export.h); position-independent for the shared library; a section per
# function and variable, so that each binary's --gc-sections drops the internals it does not reach.
set_target_properties(mxkit_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(mxkit_core PRIVATE -ffunction-sections -fdata-sections)
# Archives (.zip/.mtlz packages) through libzip, checksums through OpenSSL's libcrypto: both by pkg-config, as
# Debian ships them (libzip-dev, libssl-dev).
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET GLOBAL libzip)  # GLOBAL: the tests craft hostile archives with it
pkg_check_modules(LIBCRYPTO REQUIRED IMPORTED_TARGET libcrypto)
# Meshes to bake onto (lib/mxkit/mesh): OBJ through tinyobjloader's library, glTF through tinygltf's header,
# whose implementation lib/mxkit/mesh/gltf_reader.cpp compiles without image decoding (so only the include
# folder is taken, not Debian's prebuilt libtinygltf).
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
target_include_directories(mxkit_core SYSTEM PRIVATE $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
# Private to the code, linked wherever it is (an object library hands them on to what links it).
set(MXKIT_CORE_DEPENDENCIES pugixml::pugixml fmt::fmt nlohmann_json::nlohmann_json PkgConfig::LIBZIP
    PkgConfig::LIBCRYPTO tinyobjloader::tinyobjloader ${CMAKE_DL_LIBS})
target_link_libraries(mxkit_core PRIVATE ${MXKIT_CORE_DEPENDENCIES})
# Where the embedded libraries and the image plugin are found (platform/code_location.h): from libmxkit, the
# relative path to share/mxkit/libraries; from a tool, to share/mxkit/libraries and to the library folder; from
# the build tree, the source tree's libraries/ (library/default_libraries.h).
file(RELATIVE_PATH MXKIT_LIBDIR_TO_LIBRARIES "/prefix/${CMAKE_INSTALL_LIBDIR}" "/prefix/${CMAKE_INSTALL_DATADIR}/mxkit/libraries")
file(RELATIVE_PATH MXKIT_BINDIR_TO_LIBRARIES "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_DATADIR}/mxkit/libraries")
file(RELATIVE_PATH MXKIT_BINDIR_TO_LIBDIR "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
target_compile_definitions(mxkit_core PRIVATE
  MXKIT_LIBDIR_TO_LIBRARIES="${MXKIT_LIBDIR_TO_LIBRARIES}"
  MXKIT_BINDIR_TO_LIBRARIES="${MXKIT_BINDIR_TO_LIBRARIES}"
  MXKIT_BINDIR_TO_LIBDIR="${MXKIT_BINDIR_TO_LIBDIR}"
  MXKIT_SOURCE_LIBRARIES_DIR="${PROJECT_SOURCE_DIR}/libraries"
  MXKIT_BUILD_DIR="${PROJECT_BINARY_DIR}")
# mxkit_link_core(<target>): links the internals into a tool, test or benchmark of mxkit's own, dropping the
# code it does not reach.
function(mxkit_link_core target)
  target_link_libraries(${target} PRIVATE mxkit_core)
  target_link_options(${target} PRIVATE LINKER:--gc-sections)
endfunction()

# The same objects archived, for the image plugin: it takes from them the one internal it calls
# (image::checkImageSize). The process loading it has no libmxkit to lend it when it is a tool, and libmxkit
# does not export it; archived, only the objects it needs are linked in.
add_library(mxkit_core_archive STATIC $<TARGET_OBJECTS:mxkit_core>)
target_include_directories(mxkit_core_archive PUBLIC $<TARGET_PROPERTY:mxkit_core,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(mxkit_core_archive PUBLIC ${MXKIT_CORE_DEPENDENCIES})

add_library(mxkit SHARED)
add_library(mxkit::mxkit ALIAS mxkit)
target_link_libraries(mxkit PRIVATE mxkit_core)
target_include_directories(mxkit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(mxkit PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# The version script is the second fence, for what hidden visibility leaves exported (template code of
# third-party types declared with default visibility): only namespace mxkit, as cmake/mxkit.map says;
# --exclude-libs keeps the symbols of static libraries linked in (none today) local too.
target_link_options(mxkit PRIVATE "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/mxkit.map"
                    LINKER:--exclude-libs,ALL LINKER:--gc-sections)
set_property(TARGET mxkit APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/mxkit.map)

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
target_sources(mxkit_core PRIVATE ${MXKIT_CPU_KERNELS})
# Kernels are the evaluator's inner loops (components outside, lanes inside, a lane count known only at run
# time); -O2's cheap vectoriser leaves such loops scalar, so they are built at -O3 whatever the build type.
# -fno-trapping-math lets floor() and compare-and-select vectorise (no kernel reads floating-point exception
# flags; the values computed are the same). Loops compiled for wider instruction sets at run time
# (eval/simd.h) must round as the baseline does: -ffp-contract=off keeps a multiply and an add from being
# fused into an FMA, which the x86-64 baseline never has (so it changes nothing there).
set_source_files_properties(${MXKIT_CPU_KERNELS} PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math;-ffp-contract=off")
