# Benchmarks print figures; they are not tests. See bench/README.md.
add_executable(mxkit_bench_read read_corpus.cpp)
target_link_libraries(mxkit_bench_read PRIVATE mxkit::mxkit fmt::fmt)
add_executable(mxkit_bench_flatten flatten_corpus.cpp)
target_link_libraries(mxkit_bench_flatten PRIVATE mxkit::mxkit fmt::fmt)
