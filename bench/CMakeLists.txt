# Benchmarks print figures; they are not tests. See bench/README.md. They call the internals, and so have them
# linked in, as the tools do (lib/CMakeLists.txt).
add_executable(mxkit_bench_read read_corpus.cpp)
mxkit_link_core(mxkit_bench_read)
target_link_libraries(mxkit_bench_read PRIVATE fmt::fmt)

add_executable(mxkit_bench_eval eval_math_graph.cpp)
mxkit_link_core(mxkit_bench_eval)
target_link_libraries(mxkit_bench_eval PRIVATE fmt::fmt)
# The hand-written reference is compiled as a user would compile their own fast code.
target_compile_options(mxkit_bench_eval PRIVATE -O3)

add_executable(mxkit_bench_flatten flatten_corpus.cpp)
mxkit_link_core(mxkit_bench_flatten)
target_link_libraries(mxkit_bench_flatten PRIVATE fmt::fmt)

add_executable(mxkit_bench_bake bake_material.cpp)
mxkit_link_core(mxkit_bench_bake)
target_link_libraries(mxkit_bench_bake PRIVATE fmt::fmt)
target_compile_definitions(mxkit_bench_bake PRIVATE MXKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# mxbake against a hand-written program that writes the same EXR; the benchmark links OpenImageIO itself
# for that twin (the tools reach it only through the image plugin).
add_executable(mxkit_bench_bake_graph bake_math_graph.cpp)
mxkit_link_core(mxkit_bench_bake_graph)
target_link_libraries(mxkit_bench_bake_graph PRIVATE fmt::fmt PkgConfig::OpenImageIO)
target_compile_options(mxkit_bench_bake_graph PRIVATE -O3)
target_compile_definitions(mxkit_bench_bake_graph PRIVATE MXKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Times commands as new processes without a shell in the loop (cold_start.sh, lint.sh).
add_executable(mxkit_bench_timeit timeit.cpp)

# mxdiff: the official libraries against a copy with one input default changed (docs/mxdiff.md).
add_executable(mxkit_bench_diff diff_library.cpp)
mxkit_link_core(mxkit_bench_diff)
target_link_libraries(mxkit_bench_diff PRIVATE fmt::fmt)

# A 100k-triangle mesh baked at 2048x2048 with the math graph, and the uv rasterisation's share.
add_executable(mxkit_bench_bake_mesh bake_mesh.cpp)
mxkit_link_core(mxkit_bench_bake_mesh)
target_link_libraries(mxkit_bench_bake_mesh PRIVATE fmt::fmt)

# The tiled EXR and MIP-mapped .tx that bench/texture_memory.sh measures beside a PNG.
add_executable(mxkit_bench_texture_file texture_file.cpp)
target_link_libraries(mxkit_bench_texture_file PRIVATE PkgConfig::OpenImageIO)
