# A project of its own that uses the installed slopenav core, as a drone's software would.
cmake_minimum_required(VERSION 3.22)
project(slopenav_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(slopenav 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE slopenav::nav)
target_compile_definitions(consumer PRIVATE CONFIG_DIR="${slopenav_CONFIG_DIR}")
