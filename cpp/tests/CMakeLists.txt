# C++ unit tests: one doctest binary from every test_*.cpp here, run by ctest.
find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

# The fuzzy engine once per scalar type (engine_once.hpp); a binary links the types it evaluates.
set(FUZZYARM_TEST_ENGINES fuzzy_engine_double.cpp fuzzy_engine_float.cpp fuzzy_engine_fixed.cpp)

# A doctest binary of the given sources, with the options every test binary takes.
function(fuzzyarm_test_binary name)
  add_executable(${name} main.cpp alloc_counter.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE fuzzyarm fuzzyarm_warnings doctest::doctest)
  target_compile_definitions(${name} PRIVATE FUZZYARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(FUZZYARM_TESTS_NO_EXCEPTIONS)
    target_compile_options(${name} PRIVATE -fno-exceptions -fno-rtti)
    target_compile_definitions(${name} PRIVATE DOCTEST_CONFIG_NO_EXCEPTIONS_BUT_WITH_ALL_ASSERTS)
  endif()
  if(FUZZYARM_SANITIZE)
    target_compile_options(${name} PRIVATE -fsanitize=${FUZZYARM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${name} PRIVATE -fsanitize=${FUZZYARM_SANITIZE})
  endif()
  doctest_discover_tests(${name})
endfunction()

file(GLOB FUZZYARM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
fuzzyarm_test_binary(fuzzyarm_tests ${FUZZYARM_TEST_ENGINES} ${FUZZYARM_TEST_SOURCES})

# What a sanitizer build runs (tests/test_hardening.py, docs/DESIGN.md): the tests where memory
# safety and undefined behaviour are at stake: text and file input (the .fis and rule parsers,
# results), the engine's fixed-capacity buffers and limits, every controller's update() under
# adversarial samples and parameters, the plausibility stage, the filters and the simulator's
# buffers. Left to the plain and the asserts builds: the dynamics and closed-loop accuracy tests
# (test_model*, test_control_fuzzy, _model, _basis), whose update() paths the hardening test
# already drives under the sanitizer, and the thread tests (ThreadSanitizer's). Under
# AddressSanitizer these cost 60 % of the build (1,200 of 2,200 s of CPU at -O2 -g).
if(FUZZYARM_SANITIZE)
  file(GLOB FUZZYARM_SANITIZED_TEST_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/test_fuzzy_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_sim_*.cpp)
  list(APPEND FUZZYARM_SANITIZED_TEST_SOURCES test_result.cpp test_hardening_update.cpp
    test_control_plausibility.cpp test_control_base.cpp test_control_filters.cpp)
  fuzzyarm_test_binary(fuzzyarm_tests_sanitized ${FUZZYARM_TEST_ENGINES} ${FUZZYARM_SANITIZED_TEST_SOURCES})
endif()

# The run-time joint count with Eigen's size assertions on (no NDEBUG): its own binary, so that
# no inline function is compiled both with and without them. It evaluates double systems only.
fuzzyarm_test_binary(fuzzyarm_tests_asserts fuzzy_engine_double.cpp any_joints_asserts.cpp)
target_compile_options(fuzzyarm_tests_asserts PRIVATE -UNDEBUG)
