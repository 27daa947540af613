# A project outside homap's tree, built by tests/install/run_consumer.cmake against an installed homap.
cmake_minimum_required(VERSION 3.20)
project(homap_consumer LANGUAGES CXX)
find_package(homap 0.1 REQUIRED CONFIG)
message(STATUS "homap ${homap_VERSION} from ${homap_DIR}")
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE homap::homap)
