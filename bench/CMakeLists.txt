# Benchmarks print figures; they are not tests. See bench/README.md.
add_executable(mxkit_bench_read read_corpus.cpp)
target_link_libraries(mxkit_bench_read PRIVATE mxkit::mxkit fmt::fmt)

add_executable(mxkit_bench_eval eval_math_graph.cpp)
target_link_libraries(mxkit_bench_eval PRIVATE mxkit::mxkit fmt::fmt)
# The hand-written reference is compiled as a user would compile their own fast code.
target_compile_options(mxkit_bench_eval PRIVATE -O3)

add_executable(mxkit_bench_flatten flatten_corpus.cpp)
target_link_libraries(mxkit_bench_flatten PRIVATE mxkit::mxkit fmt::fmt)

add_executable(mxkit_bench_bake bake_material.cpp)
target_link_libraries(mxkit_bench_bake PRIVATE mxkit::mxkit fmt::fmt)
target_compile_definitions(mxkit_bench_bake PRIVATE MXKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# mxbake against a hand-written program that writes the same EXR; the benchmark links OpenImageIO itself
# for that twin (the tools reach it only through the image plugin).
add_executable(mxkit_bench_bake_graph bake_math_graph.cpp)
target_link_libraries(mxkit_bench_bake_graph PRIVATE mxkit::mxkit fmt::fmt PkgConfig::OpenImageIO)
target_compile_options(mxkit_bench_bake_graph PRIVATE -O3)
target_compile_definitions(mxkit_bench_bake_graph PRIVATE MXKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Times commands as new processes without a shell in the loop (cold_start.sh, lint.sh).
add_executable(mxkit_bench_timeit timeit.cpp)

# mxdiff: the official libraries against a copy with one input default changed (docs/mxdiff.md).
add_executable(mxkit_bench_diff diff_library.cpp)
target_link_libraries(mxkit_bench_diff PRIVATE mxkit::mxkit fmt::fmt)

# A 100k-triangle mesh baked at 2048x2048 with the math graph, and the uv rasterisation's share.
add_executable(mxkit_bench_bake_mesh bake_mesh.cpp)
target_link_libraries(mxkit_bench_bake_mesh PRIVATE mxkit::mxkit fmt::fmt)

# The tiled EXR and MIP-mapped .tx that bench/texture_memory.sh measures beside a PNG.
add_executable(mxkit_bench_texture_file texture_file.cpp)
target_link_libraries(mxkit_bench_texture_file PRIVATE PkgConfig::OpenImageIO)
