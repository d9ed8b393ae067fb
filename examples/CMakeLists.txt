# Programs that use fuzzyarm as an installed CMake package, as a firmware project would.
cmake_minimum_required(VERSION 3.18)
project(fuzzyarm_examples LANGUAGES CXX)
find_package(fuzzyarm 0.1 REQUIRED)
find_package(Threads REQUIRED)  # realtime_loop's periodic thread

file(GLOB FUZZYARM_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${FUZZYARM_EXAMPLE_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fuzzyarm::fuzzyarm Threads::Threads)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic -fno-exceptions -fno-rtti)
endforeach()
