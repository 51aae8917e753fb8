# Benchmarks print figures; they are not tests. See bench/README.md.
add_executable(mxkit_bench_read read_corpus.cpp)
target_link_libraries(mxkit_bench_read PRIVATE mxkit::mxkit fmt::fmt)

add_executable(mxkit_bench_bake bake_material.cpp)
target_link_libraries(mxkit_bench_bake PRIVATE mxkit::mxkit fmt::fmt)
target_compile_definitions(mxkit_bench_bake PRIVATE MXKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
