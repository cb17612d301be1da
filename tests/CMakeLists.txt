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
foreach(t ${VARM_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE varm_io varm_test_support GTest::gtest_main ${orocos_kdl_LIBRARIES})
  target_include_directories(${t} PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_compile_definitions(${t} PRIVATE VARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60)
endforeach()
