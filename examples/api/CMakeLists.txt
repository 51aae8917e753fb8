# A consumer of an installed mxkit: cmake -S examples/api -B build-example -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(mxkit_api_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(mxkit REQUIRED)
add_executable(lint_and_eval lint_and_eval.cpp)
target_link_libraries(lint_and_eval PRIVATE mxkit::mxkit)
