# libFuzzer targets (-DMXKIT_FUZZ=ON with -DCMAKE_CXX_COMPILER=clang++-14). The top-level CMakeLists builds
# everything with ASan+UBSan and -fsanitize=fuzzer-no-link in this mode; each target here links libFuzzer.
# See fuzz/README.md.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MXKIT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()
foreach(target reader value xinclude compile lint)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  mxkit_link_core(fuzz_${target})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
