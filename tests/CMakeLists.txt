find_package(GTest REQUIRED)
find_package(orocos_kdl REQUIRED)
include(GoogleTest)

add_library(varm_test_support STATIC
  support/sample_arms.cpp
  support/alloc_counter.cpp
  support/run_cli.cpp
)
target_link_libraries(varm_test_support PUBLIC varm)
target_include_directories(varm_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(varm_test_support PRIVATE VARM_EXECUTABLE="$<TARGET_FILE:varm_cli>")
add_dependencies(varm_test_support varm_cli)

# One test file per source file: tests/test_<source>.cpp.
file(GLOB VARM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(VARM_TESTS)
foreach(src ${VARM_TEST_SOURCES})
  get_filename_component(t ${src} NAME_WE)
  list(APPEND VARM_TESTS ${t})
endforeach()
# The tests share one precompiled header (gtest, Eigen): built once by
# varm_test_pch, reused by every test (same flags and definitions).
set(VARM_TEST_DEFINITIONS VARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(VARM_TEST_LIBRARIES varm_io varm_test_support GTest::gtest_main ${orocos_kdl_LIBRARIES})
if(VARM_PCH)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/varm_test_pch.cpp "// only carries the tests' precompiled header\n")
  add_library(varm_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/varm_test_pch.cpp)
  target_link_libraries(varm_test_pch PRIVATE ${VARM_TEST_LIBRARIES})
  target_include_directories(varm_test_pch PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_compile_definitions(varm_test_pch PRIVATE ${VARM_TEST_DEFINITIONS})
  target_precompile_headers(varm_test_pch PRIVATE <gtest/gtest.h> <Eigen/Dense> <Eigen/StdVector>
                            <cmath> <random> <sstream> <string> <vector>)
endif()
foreach(t ${VARM_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE ${VARM_TEST_LIBRARIES})
  target_include_directories(${t} PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_compile_definitions(${t} PRIVATE ${VARM_TEST_DEFINITIONS})
  if(VARM_PCH)
    target_precompile_headers(${t} REUSE_FROM varm_test_pch)
  endif()
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60)
endforeach()

# Everything ctest runs: `cmake --build build --target varm_tests` (scripts/go test).
add_custom_target(varm_tests)
add_dependencies(varm_tests ${VARM_TESTS} varm_cli)
