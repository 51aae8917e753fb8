find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

# The shared test corpus (official MaterialX libraries and test suite). A user's clone has none: the tests
# that need it then report themselves skipped.
set(MXKIT_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/corpus" CACHE PATH "The shared MaterialX test corpus")
get_filename_component(MXKIT_CORPUS_DIR "${MXKIT_CORPUS_DIR}" ABSOLUTE)
set(MXKIT_TEST_ENV "MXKIT_CORPUS_DIR=${MXKIT_CORPUS_DIR}" "MXKIT_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data")
if(MXKIT_SANITIZE)
  # OpenImageIO (dlopen'd by the image plugin) and the libraries it pulls in are not sanitized; their
  # leaks at exit are suppressed by name (lsan.supp lists third-party libraries only, never mxkit's own).
  list(APPEND MXKIT_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0"
       "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
       # intercept_tls_get_addr=0: GCC 12's __tls_get_addr interceptor takes a dynamic TLS block (of a
       # dlopen'ed library: the image plugin's) that malloc happens to place at a page offset equal to glibc
       # 2.19's TLS header size for such a header, and LeakSanitizer's tracer then reads the bogus range and
       # crashes at exit ("Tracer caught signal 11"; google/sanitizers#1322; later runtimes fixed it). Leaks are
       # still checked: the blocks are ordinary heap blocks to it then.
       "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:intercept_tls_get_addr=0"
       # The install test's consumer project links the sanitized libmxkit, so it is built sanitized too.
       "MXKIT_CONSUMER_FLAGS=-fsanitize=address,undefined")
endif()

# Unit tests: small, self-contained, no corpus.
file(GLOB MXKIT_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(mxkit_unit_tests ${MXKIT_UNIT_TESTS})
# The tests call the internals: they have them linked in, as the tools do (lib/CMakeLists.txt).
mxkit_link_core(mxkit_unit_tests)
target_link_libraries(mxkit_unit_tests PRIVATE doctest::doctest nlohmann_json::nlohmann_json PkgConfig::LIBZIP)
target_compile_definitions(mxkit_unit_tests PRIVATE MXKIT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# test_api_agreement.cpp runs the tools to compare them with the C++ API.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_api_agreement.cpp APPEND PROPERTY
             COMPILE_DEFINITIONS MXKIT_TOOLS_DIR="$<TARGET_FILE_DIR:mxlint>")
add_dependencies(mxkit_unit_tests mxlint mxbake mxeval mxdiff)
doctest_discover_tests(mxkit_unit_tests TEST_PREFIX "unit: " PROPERTIES ENVIRONMENT "${MXKIT_TEST_ENV}")
# ctest takes a ';' in a test case's name as a list separator: the case becomes two entries whose filters
# match no test case, and it is never run (while "passing"). Names must not hold one.
add_test(NAME "unit test names hold no ';'"
         COMMAND sh -c "! \"$1\" --list-test-cases --no-version | grep -n ';'" sh $<TARGET_FILE:mxkit_unit_tests>)

# Corpus tests: one process walks the shared corpus; exit 77 (skipped) when it is absent.
file(GLOB MXKIT_CORPUS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*.cpp)
add_executable(mxkit_corpus_tests ${MXKIT_CORPUS_TESTS})
mxkit_link_core(mxkit_corpus_tests)
target_link_libraries(mxkit_corpus_tests PRIVATE doctest::doctest)
# Some corpus tests check the project's own libraries/ against the official ones.
target_compile_definitions(mxkit_corpus_tests PRIVATE MXKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME "corpus" COMMAND mxkit_corpus_tests)
set_tests_properties("corpus" PROPERTIES ENVIRONMENT "${MXKIT_TEST_ENV}" SKIP_RETURN_CODE 77)

# CLI tests: each script drives the installed-layout tools as a user would.
file(GLOB MXKIT_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(script ${MXKIT_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME "cli: ${name}" COMMAND bash ${script})
  set_tests_properties("cli: ${name}" PROPERTIES SKIP_RETURN_CODE 77
    ENVIRONMENT "${MXKIT_TEST_ENV};MXKIT_BIN=$<TARGET_FILE_DIR:mxlint>;MXKIT_SOURCE=${PROJECT_SOURCE_DIR}")
endforeach()
