# A project that uses an installed mxkit the way a studio tool would.
cmake_minimum_required(VERSION 3.25)
project(mxkit_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(mxkit REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mxkit::mxkit)
