cmake_minimum_required(VERSION 3.18)
project(fuzzyarm VERSION 0.1.0 DESCRIPTION "Realtime fuzzy gravity control for robot arms" LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(FUZZYARM_TOP_LEVEL ON)
else()
  set(FUZZYARM_TOP_LEVEL OFF)
endif()

option(FUZZYARM_BUILD_PYTHON "Build the pybind11 extension fuzzyarm._core" OFF)
option(FUZZYARM_BUILD_TESTS "Build the C++ unit tests (doctest)" ${FUZZYARM_TOP_LEVEL})
option(FUZZYARM_BUILD_BENCH "Build bench/fuzzyarm-bench (Google Benchmark)" OFF)
option(FUZZYARM_WERROR "Treat warnings as errors (CI)" OFF)
option(FUZZYARM_TESTS_NO_EXCEPTIONS "Build the C++ tests with -fno-exceptions -fno-rtti, as embedded users do" ON)
set(FUZZYARM_SANITIZE "" CACHE STRING "Sanitizers for tests, e.g. address,undefined or thread")
# Link-time optimization of the extension (docs/DESIGN.md, "Build, format and the quick loop").
option(FUZZYARM_LTO "Link-time optimization of the Python extension" OFF)
option(FUZZYARM_CCACHE "Compile through ccache when it is installed" ON)

if(FUZZYARM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(FUZZYARM_CCACHE_PROGRAM ccache)
  if(FUZZYARM_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${FUZZYARM_CCACHE_PROGRAM}")
    message(STATUS "fuzzyarm: compiling through ${FUZZYARM_CCACHE_PROGRAM}")
  endif()
endif()

include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# --- Eigen 3.4: the system package, else the cmeel-eigen wheel of the build interpreter.
find_package(Eigen3 3.4 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  # Under pip's build isolation the cmeel .pth is not processed, so ask the
  # interpreter where the cmeel package lives; its prefix sits beside it.
  find_package(Python COMPONENTS Interpreter QUIET)
  if(Python_EXECUTABLE)
    execute_process(
      COMMAND "${Python_EXECUTABLE}" -c
              "import cmeel, pathlib; print(pathlib.Path(cmeel.__file__).resolve().parent.parent / 'cmeel.prefix')"
      OUTPUT_VARIABLE FUZZYARM_CMEEL_PREFIX OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  endif()
  if(FUZZYARM_CMEEL_PREFIX)
    find_package(Eigen3 3.4 REQUIRED NO_MODULE PATHS "${FUZZYARM_CMEEL_PREFIX}" NO_DEFAULT_PATH)
    message(STATUS "fuzzyarm: Eigen from cmeel at ${FUZZYARM_CMEEL_PREFIX}")
  else()
    message(FATAL_ERROR "Eigen 3.4 not found: install libeigen3-dev, or pip install cmeel-eigen")
  endif()
endif()

# --- The core: header-only, no Python, no exceptions needed.
add_library(fuzzyarm INTERFACE)
add_library(fuzzyarm::fuzzyarm ALIAS fuzzyarm)
target_include_directories(fuzzyarm INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fuzzyarm INTERFACE Eigen3::Eigen)
target_compile_features(fuzzyarm INTERFACE cxx_std_17)

# Warning flags for our own targets (not exported to users).
add_library(fuzzyarm_warnings INTERFACE)
target_compile_options(fuzzyarm_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${FUZZYARM_WERROR}>:-Werror>)

if(FUZZYARM_BUILD_PYTHON)
  find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
  find_package(pybind11 CONFIG REQUIRED)
  # Compiled by what the code does (docs/DESIGN.md, "Build, format and the quick loop"):
  # - python/src/kernels/: the long loops, without pybind11: the fuzzy engine once per scalar
  #   type (it was instantiated in three binding files, 45 s of -O3 each) and the closed-loop
  #   simulation once per joint count; at the build type's flags (-O3).
  # - the binding files whose C++ work per call is small beside pybind11's (controllers,
  #   simulator and fuzzy-system glue, the module): -Os, as pybind11's OPT_SIZE; their -O3
  #   build was mostly template instantiation and optimization of glue (bind_control 114 s -> 67 s).
  # - the numeric binding files (model dynamics, metrics over whole runs, noise): -O3, their
  #   C++ work per call is not small.
  # Link order matters: an inline function compiled in several files (Arm dynamics, a
  # controller's update, pybind11's dispatcher) is kept once, from the first object that has
  # it, so the -O3 objects come first and their copies are the ones linked.
  file(GLOB FUZZYARM_KERNEL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/src/kernels/*.cpp)
  file(GLOB FUZZYARM_BINDING_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/src/*.cpp)
  set(FUZZYARM_GLUE_SOURCES bind_control.cpp bind_simulator.cpp bind_fuzzy.cpp module.cpp)
  list(TRANSFORM FUZZYARM_GLUE_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/python/src/)
  list(REMOVE_ITEM FUZZYARM_BINDING_SOURCES ${FUZZYARM_GLUE_SOURCES})
  set_source_files_properties(${FUZZYARM_GLUE_SOURCES} PROPERTIES COMPILE_OPTIONS $<$<NOT:$<CONFIG:Debug>>:-Os>)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ${FUZZYARM_LTO})
  add_library(fuzzyarm_py_kernels OBJECT ${FUZZYARM_KERNEL_SOURCES})
  set_target_properties(fuzzyarm_py_kernels PROPERTIES POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(fuzzyarm_py_kernels PRIVATE fuzzyarm fuzzyarm_warnings)
  # pybind11 adds -flto itself unless CMAKE_INTERPROCEDURAL_OPTIMIZATION is defined; define it
  # for these targets only, so the tests keep their own flags.
  pybind11_add_module(_core MODULE $<TARGET_OBJECTS:fuzzyarm_py_kernels> ${FUZZYARM_BINDING_SOURCES}
                      ${FUZZYARM_GLUE_SOURCES})
  unset(CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  target_link_libraries(_core PRIVATE fuzzyarm fuzzyarm_warnings)
  target_compile_definitions(_core PRIVATE FUZZYARM_VERSION="${PROJECT_VERSION}")
  find_package(Threads REQUIRED)
  target_link_libraries(_core PRIVATE Threads::Threads)
  install(TARGETS _core LIBRARY DESTINATION fuzzyarm)
  # The realtime loop as a program of the wheel, beside the package (`fuzzyarm realtime` runs it);
  # the same source the installed-package examples build.
  add_executable(realtime_loop ${PROJECT_SOURCE_DIR}/examples/realtime_loop.cpp)
  target_link_libraries(realtime_loop PRIVATE fuzzyarm fuzzyarm_warnings Threads::Threads)
  target_compile_options(realtime_loop PRIVATE -fno-exceptions -fno-rtti)
  install(TARGETS realtime_loop RUNTIME DESTINATION fuzzyarm)
endif()

if(FUZZYARM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(cpp/tests)
endif()

if(FUZZYARM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# --- CMake package: find_package(fuzzyarm) + fuzzyarm::fuzzyarm (not inside a wheel).
if(NOT SKBUILD)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY cpp/include/fuzzyarm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS fuzzyarm EXPORT fuzzyarmTargets)
  install(EXPORT fuzzyarmTargets NAMESPACE fuzzyarm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzyarm)
  configure_package_config_file(cmake/fuzzyarmConfig.cmake.in
    ${PROJECT_BINARY_DIR}/fuzzyarmConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzyarm)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/fuzzyarmConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/fuzzyarmConfig.cmake ${PROJECT_BINARY_DIR}/fuzzyarmConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzyarm)
endif()
