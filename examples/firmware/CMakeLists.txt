# Firmware example: fuzzyarm on a Cortex-M under QEMU (semihosting output).
#
#   cmake -S examples/firmware -B build/fw-m0  -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake -DFUZZYARM_ARM_CPU=cortex-m0
#   cmake -S examples/firmware -B build/fw-m4f -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake -DFUZZYARM_ARM_CPU=cortex-m4f
#   cmake --build build/fw-m4f && qemu-system-arm -M mps2-an386 -semihosting -nographic -kernel build/fw-m4f/fuzzyarm_fw.elf
#
# cortex-m0 (micro:bit, no FPU): fixed-point fuzzy only. cortex-m3 (mps2-an385): the same.
# cortex-m4f (mps2-an386): fixed-point fuzzy and the float FuzzyPDGravity step.
cmake_minimum_required(VERSION 3.18)
project(fuzzyarm_firmware LANGUAGES C CXX)

# The library as a subproject: header-only, so only its include path and Eigen's are used.
get_filename_component(FUZZYARM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(FUZZYARM_BUILD_TESTS OFF CACHE BOOL "" FORCE)
add_subdirectory(${FUZZYARM_ROOT} fuzzyarm EXCLUDE_FROM_ALL)

# Generated fuzzy tables (host_reference --headers DIR); the committed copies by default.
set(FUZZYARM_FW_GENERATED_DIR ${CMAKE_CURRENT_SOURCE_DIR}/generated CACHE PATH "Directory of pd49_fixed.hpp, pd7_fixed.hpp, pd7_float.hpp, basis_fixed.hpp")

if(FUZZYARM_ARM_CPU STREQUAL "cortex-m0")
  set(board_ld microbit.ld)
else()
  set(board_ld mps2.ld)
endif()
set(with_controller 0)
if(FUZZYARM_ARM_CPU STREQUAL "cortex-m4f")
  set(with_controller 1)
endif()

add_executable(fuzzyarm_fw app.cpp startup.c)
set_target_properties(fuzzyarm_fw PROPERTIES SUFFIX .elf)
target_include_directories(fuzzyarm_fw PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${FUZZYARM_FW_GENERATED_DIR})
target_link_libraries(fuzzyarm_fw PRIVATE fuzzyarm::fuzzyarm)
target_compile_features(fuzzyarm_fw PRIVATE cxx_std_17)
target_compile_definitions(fuzzyarm_fw PRIVATE
  FWARE_CONTROLLER=${with_controller}
  NDEBUG EIGEN_NO_DEBUG EIGEN_DONT_VECTORIZE EIGEN_NO_MALLOC
  # Small fuzzy-engine limits: evaluate()'s scratch arrays live on the stack (16 kB RAM on the M0).
  FUZZYARM_FUZZY_MAX_INPUTS=4 FUZZYARM_FUZZY_MAX_OUTPUTS=2 FUZZYARM_FUZZY_MAX_TERMS=16
  FUZZYARM_FUZZY_MAX_INPUT_TERMS=32 FUZZYARM_FUZZY_MAX_RULES=64 FUZZYARM_FUZZY_MAX_BREAKPOINTS=64)
target_compile_options(fuzzyarm_fw PRIVATE -Os -g -Wall -Wextra $<$<COMPILE_LANGUAGE:CXX>:-Wpedantic> -Werror -ffp-contract=off -fstack-usage
  -Wno-psabi  # notes on a GCC 7.1 ABI change for small structs passed by value (Fixed): no mixing with older objects
  # GCC 12 at -Os reports acc[] in SystemView::evaluate as maybe-uninitialized (it is written for k < W first).
  -Wno-maybe-uninitialized)
target_link_options(fuzzyarm_fw PRIVATE
  -nostartfiles
  -L${CMAKE_CURRENT_SOURCE_DIR} -T${CMAKE_CURRENT_SOURCE_DIR}/${board_ld}
  -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/fuzzyarm_fw.map -Wl,--print-memory-usage)

if(FUZZYARM_ARM_SIZE)
  add_custom_command(TARGET fuzzyarm_fw POST_BUILD COMMAND ${FUZZYARM_ARM_SIZE} $<TARGET_FILE:fuzzyarm_fw>)
endif()
