# The command-line tools: each parses flags, calls the mxkit library and prints.
add_library(mxkit_cli STATIC common/cli.cpp common/heap.cpp)
target_include_directories(mxkit_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The tools call mxkit's internals, which libmxkit does not export: each has them linked in (mxkit_link_core),
# and so does not load libmxkit at all. mxkit_cli takes only their headers and dependencies, so that the
# objects are linked into the tools themselves and not into its archive.
target_include_directories(mxkit_cli PUBLIC $<TARGET_PROPERTY:mxkit_core,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(mxkit_cli PUBLIC fmt::fmt CLI11::CLI11 nlohmann_json::nlohmann_json)

set(MXKIT_TOOLS mxlint mxflatten mxeval mxbake mxdiff)
foreach(tool ${MXKIT_TOOLS})
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE mxkit_cli)
  mxkit_link_core(${tool})
  install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()

# Man pages and shell completions, generated after each tool is linked from its own --help (cmake/cli-docs.sh),
# into build/share/cli/ and installed where man, bash-completion, zsh and fish look for them.
set(MXKIT_CLI_DOCS_DIR ${PROJECT_BINARY_DIR}/share/cli)
set(cli_docs)
foreach(tool ${MXKIT_TOOLS})
  set(outputs ${MXKIT_CLI_DOCS_DIR}/${tool}.1 ${MXKIT_CLI_DOCS_DIR}/${tool}.bash
              ${MXKIT_CLI_DOCS_DIR}/_${tool} ${MXKIT_CLI_DOCS_DIR}/${tool}.fish)
  add_custom_command(OUTPUT ${outputs}
    COMMAND sh ${PROJECT_SOURCE_DIR}/cmake/cli-docs.sh $<TARGET_FILE:${tool}> ${tool} ${PROJECT_VERSION} ${MXKIT_CLI_DOCS_DIR}
            "${MXKIT_TOOLS}"
    DEPENDS ${tool} ${PROJECT_SOURCE_DIR}/cmake/cli-docs.sh ${PROJECT_SOURCE_DIR}/cmake/cli-docs.awk
    COMMENT "Man page and completions of ${tool}" VERBATIM)
  list(APPEND cli_docs ${outputs})
  install(FILES ${MXKIT_CLI_DOCS_DIR}/${tool}.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES ${MXKIT_CLI_DOCS_DIR}/${tool}.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          RENAME ${tool})
  install(FILES ${MXKIT_CLI_DOCS_DIR}/_${tool} DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
  install(FILES ${MXKIT_CLI_DOCS_DIR}/${tool}.fish DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d)
endforeach()
add_custom_target(mxkit_cli_docs ALL DEPENDS ${cli_docs})
