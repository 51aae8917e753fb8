# mxkit-libgen: expands the compact node tables (*.table) into the .mtlx files of libraries/.
add_executable(mxkit-libgen main.cpp table.cpp)
target_link_libraries(mxkit-libgen PRIVATE mxkit::mxkit CLI11::CLI11)

# The tables, in the order the generator reads them (a later table may refer to an earlier one's nodedefs).
set(MXKIT_LIBGEN_TABLES
  ${CMAKE_CURRENT_SOURCE_DIR}/targets.table
  ${CMAKE_CURRENT_SOURCE_DIR}/stdlib.table
  ${CMAKE_CURRENT_SOURCE_DIR}/stdlib_cpu.table
  ${CMAKE_CURRENT_SOURCE_DIR}/pbrlib.table
  ${CMAKE_CURRENT_SOURCE_DIR}/bxdf.table)
# The other official libraries, and bxdf's Lama and translation nodes (XIncluded by bxdf_defs.mtlx).
list(APPEND MXKIT_LIBGEN_TABLES
  ${CMAKE_CURRENT_SOURCE_DIR}/bxdf_lama.table
  ${CMAKE_CURRENT_SOURCE_DIR}/bxdf_translation.table
  ${CMAKE_CURRENT_SOURCE_DIR}/lights.table
  ${CMAKE_CURRENT_SOURCE_DIR}/nprlib.table
  ${CMAKE_CURRENT_SOURCE_DIR}/cmlib.table)

# `ninja libraries` regenerates libraries/ in the source tree.
add_custom_target(libraries
  COMMAND mxkit-libgen -o ${PROJECT_SOURCE_DIR}/libraries ${MXKIT_LIBGEN_TABLES}
  DEPENDS mxkit-libgen ${MXKIT_LIBGEN_TABLES}
  COMMENT "Regenerating libraries/ from tools/libgen/*.table")

if(MXKIT_BUILD_TESTS)
  # Fails when a committed file in libraries/ is not exactly what the tables generate.
  list(JOIN MXKIT_LIBGEN_TABLES "|" tables_arg)
  add_test(NAME "libgen: libraries/ is up to date"
    COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:mxkit-libgen> "-DTABLES=${tables_arg}"
            -DCOMMITTED=${PROJECT_SOURCE_DIR}/libraries -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/up_to_date
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_up_to_date.cmake)
endif()

if(MXKIT_BUILD_TESTS)
  # A malformed table stops the generator with the table's file and line.
  add_test(NAME "libgen: rejects a variant that binds no types"
    COMMAND mxkit-libgen -o ${CMAKE_CURRENT_BINARY_DIR}/rejected ${CMAKE_CURRENT_SOURCE_DIR}/testdata/unbound_variant.table)
  set_tests_properties("libgen: rejects a variant that binds no types" PROPERTIES
    PASS_REGULAR_EXPRESSION "unbound_variant.table:3: variant color3FA of add does not name its types")
endif()
