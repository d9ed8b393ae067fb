# C++ unit tests: one doctest binary from every test_*.cpp here, run by ctest.
find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

# A doctest binary of the given sources, with the options every test binary takes.
function(fuzzyarm_test_binary name)
  add_executable(${name} main.cpp alloc_counter.cpp fuzzy_engine_instances.cpp ${ARGN})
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
fuzzyarm_test_binary(fuzzyarm_tests ${FUZZYARM_TEST_SOURCES})

# The run-time joint count with Eigen's size assertions on (no NDEBUG): its own binary, so that
# no inline function is compiled both with and without them.
fuzzyarm_test_binary(fuzzyarm_tests_asserts any_joints_asserts.cpp)
target_compile_options(fuzzyarm_tests_asserts PRIVATE -UNDEBUG)
