cmake_minimum_required(VERSION 3.25)
project(mxkit VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Validate, package, evaluate and bake MaterialX node libraries")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MXKIT_BUILD_TESTS "Build the unit and CLI tests" ON)
option(MXKIT_BUILD_BENCH "Build the benchmarks" ON)
option(MXKIT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (halt on UB)" OFF)
option(MXKIT_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang, e.g. -DCMAKE_CXX_COMPILER=clang++-14)" OFF)
option(MXKIT_INSTALL_STRIP "Strip the installed library, plugin and tools of debug information and symbol tables" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

# An install is for users, not debuggers: the RelWithDebInfo build's debug info would make it 123 MB
# instead of 5 MB. `cmake --install` strips unless MXKIT_INSTALL_STRIP=OFF, or CMAKE_INSTALL_DO_STRIP is
# given to the install script (cmake -DCMAKE_INSTALL_DO_STRIP=0 -P build/cmake_install.cmake). This rule
# comes before every add_subdirectory so that it runs before their install rules (policy CMP0082).
if(MXKIT_INSTALL_STRIP)
  install(CODE "if(NOT DEFINED CMAKE_INSTALL_DO_STRIP)\n  set(CMAKE_INSTALL_DO_STRIP TRUE)\nendif()")
endif()

# Every dependency comes from the system (Debian packages); nothing is downloaded or vendored.
find_package(pugixml REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
# OpenImageIO through pkg-config: Debian's CMake package for it names the command-line tools and Python
# bindings of other packages (openimageio-tools, python3-imath), and fails without them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_compile_options(-Wall -Wextra -Wpedantic)
if(MXKIT_SANITIZE OR MXKIT_FUZZ)
  # Every target, the library, the plugin, the tools and the tests, so that a bad access anywhere is caught.
  # UB halts (-fno-sanitize-recover) so that a test cannot pass over it.
  set(MXKIT_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${MXKIT_SANITIZER_FLAGS})
  add_link_options(${MXKIT_SANITIZER_FLAGS})
endif()
if(MXKIT_FUZZ)
  # Coverage instrumentation for libFuzzer in every object; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(lib)
add_subdirectory(plugins)
add_subdirectory(apps)

if(MXKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(tools)
add_subdirectory(python)
if(MXKIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MXKIT_FUZZ)
  add_subdirectory(fuzz)
endif()

# The embedded libraries without their CPU kernels' sources (compiled into libmxkit); the JSON Schemas and
# docs the tools' --help and reports point at; the licence.
install(DIRECTORY libraries/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mxkit/libraries
        PATTERN "cpu/*.cpp" EXCLUDE PATTERN "cpu/*.h" EXCLUDE)
install(DIRECTORY schemas/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mxkit/schemas)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mxkit/docs)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

include(CMakePackageConfigHelpers)
set(MXKIT_INSTALL_LIBRARIES_DIR ${CMAKE_INSTALL_DATADIR}/mxkit/libraries)
configure_package_config_file(cmake/mxkitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mxkitConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mxkit
  PATH_VARS MXKIT_INSTALL_LIBRARIES_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mxkitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mxkitConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/mxkitConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mxkit)
install(EXPORT mxkitTargets NAMESPACE mxkit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mxkit)
