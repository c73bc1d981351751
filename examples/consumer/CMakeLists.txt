# A project that builds against an installed fpx:
#   cmake -S examples/consumer -B consumer-build -DCMAKE_PREFIX_PATH=<fpx prefix>
cmake_minimum_required(VERSION 3.22)
project(fpx_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fpx 0.1 REQUIRED)

add_executable(plan_route plan_route.cpp)
target_link_libraries(plan_route PRIVATE fpx::floorplan fpx::coverage)
