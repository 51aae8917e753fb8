# The command-line tools: each parses flags, calls the mxkit library and prints.
add_library(mxkit_cli STATIC common/cli.cpp common/heap.cpp)
target_include_directories(mxkit_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mxkit_cli PUBLIC mxkit::mxkit fmt::fmt CLI11::CLI11 nlohmann_json::nlohmann_json)

foreach(tool mxlint mxflatten mxeval mxbake mxdiff)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE mxkit_cli)
  # Installed tools find libmxkit in ../lib.
  set_target_properties(${tool} PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
