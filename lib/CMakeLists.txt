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
target_link_libraries(mxkit PRIVATE pugixml::pugixml fmt::fmt nlohmann_json::nlohmann_json PkgConfig::LIBZIP
                      PkgConfig::LIBCRYPTO ${CMAKE_DL_LIBS})
set_target_properties(mxkit PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET default)
# Where tools run from a build tree find the embedded libraries (installed tools use share/mxkit/libraries).
target_compile_definitions(mxkit PRIVATE
  MXKIT_SOURCE_LIBRARIES_DIR="${PROJECT_SOURCE_DIR}/libraries"
  MXKIT_INSTALL_LIBRARIES_SUBDIR="${CMAKE_INSTALL_DATADIR}/mxkit/libraries"
  MXKIT_BUILD_DIR="${PROJECT_BINARY_DIR}")

install(TARGETS mxkit EXPORT mxkitTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY mxkit/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mxkit FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/mxkit/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mxkit)

# Native CPU kernels live beside the embedded libraries' cpu implementation files, as the seed's layout asks.
file(GLOB_RECURSE MXKIT_CPU_KERNELS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/libraries/*/cpu/*.cpp)
target_sources(mxkit PRIVATE ${MXKIT_CPU_KERNELS})
# Kernels are the evaluator's inner loops (components outside, lanes inside, a lane count known only at run
# time); -O2's cheap vectoriser leaves such loops scalar, so they are built at -O3 whatever the build type.
set_source_files_properties(${MXKIT_CPU_KERNELS} PROPERTIES COMPILE_OPTIONS "-O3")
