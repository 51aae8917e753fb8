# mxkit-libgen: expands the compact node tables (*.table) into the .mtlx files of libraries/.
add_executable(mxkit-libgen main.cpp table.cpp)
mxkit_link_core(mxkit-libgen)
target_link_libraries(mxkit-libgen PRIVATE CLI11::CLI11)

# The tables, in the order the generator reads them (a later table may refer to an earlier one's nodedefs).
set(MXKIT_LIBGEN_TABLES
  ${CMAKE_CURRENT_SOURCE_DIR}/targets.table
  ${CMAKE_CURRENT_SOURCE_DIR}/stdlib.table
  ${CMAKE_CURRENT_SOURCE_DIR}/stdlib_cpu.table
  ${CMAKE_CURRENT_SOURCE_DIR}/pbrlib.table
  ${CMAKE_CURRENT_SOURCE_DIR}/pbrlib_cpu.table
  ${CMAKE_CURRENT_SOURCE_DIR}/bxdf.table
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
  # A malformed table stops the generator with the table's file and line, and the message `expected`.
  function(libgen_rejects name table expected)
    add_test(NAME "libgen: rejects ${name}"
      COMMAND mxkit-libgen -o ${CMAKE_CURRENT_BINARY_DIR}/rejected ${CMAKE_CURRENT_SOURCE_DIR}/testdata/${table})
    set_tests_properties("libgen: rejects ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${table}:${expected}")
  endfunction()
  libgen_rejects("a variant that binds no types" unbound_variant.table "3: variant color3FA of add does not name its types")
  # @implementations reads which nodedefs its target implements from the target's generated <targetdef>.
  libgen_rejects("implementations for a target without a targetdef" implementations_without_targetdef.table
                 "5: @implementations target=nosuch: no <targetdef> of that name generated earlier")
endif()
