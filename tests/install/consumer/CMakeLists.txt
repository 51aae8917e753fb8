# A project that uses an installed mxkit the way a studio tool would: find_package(mxkit), link
# mxkit::mxkit, and check that libmxkit finds the libraries the package names (mxkit_LIBRARIES_DIR).
cmake_minimum_required(VERSION 3.25)
project(mxkit_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(mxkit REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mxkit::mxkit)
target_compile_definitions(consumer PRIVATE CONSUMER_LIBRARIES_DIR="${mxkit_LIBRARIES_DIR}")
