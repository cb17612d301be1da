find_package(GTest REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(fcl REQUIRED)  # the reference of the 3D clearance tests (tests/support/fcl_arm.hpp)
include(GoogleTest)

# VARM_TEST_SANITIZE (ASan build): the sanitizers of the test files alone, in place of
# VARM_SANITIZE's address,undefined. scripts/go asan gives `address`: a batch of test files
# compiled in 12 CPU-s with it against 16 with UBSan too (-O0, whose UBSan checks are all
# inline). The core, io, CLI and fuzz targets keep both; the templates both sides instantiate
# are the core's (its archives are linked first, see VARM_TEST_OPTIMIZE).
set(VARM_TEST_SANITIZE "" CACHE STRING "Sanitizers of the test files alone, e.g. address (VARM_SANITIZE builds)")
if(VARM_SANITIZE AND VARM_TEST_SANITIZE)
  get_directory_property(test_options COMPILE_OPTIONS)
  list(REMOVE_ITEM test_options -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  list(APPEND test_options -fsanitize=${VARM_TEST_SANITIZE})
  set_directory_properties(PROPERTIES COMPILE_OPTIONS "${test_options}")
endif()

add_library(varm_test_support STATIC
  support/sample_arms.cpp
  support/alloc_counter.cpp
  support/run_cli.cpp
)
target_link_libraries(varm_test_support PUBLIC varm)
target_include_directories(varm_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(varm_test_support PRIVATE VARM_EXECUTABLE="$<TARGET_FILE:varm_cli>")

# One test file per source file: tests/<subsystem>/test_<source>.cpp, all in one executable
# so that VARM_UNITY can compile them in batches (gtest, Eigen and KDL parsed
# and instantiated once per batch, not once per file). ctest still runs each
# TEST in a process of its own.
file(GLOB_RECURSE VARM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(varm_unit_tests ${VARM_TEST_SOURCES})
# urdfdom: the independent whole-robot check (tests/support/robot_check.hpp) reads the URDF itself.
target_link_libraries(varm_unit_tests PRIVATE varm_io varm_test_support GTest::gtest_main ${orocos_kdl_LIBRARIES} fcl
                      urdfdom::urdfdom_model)
target_include_directories(varm_unit_tests PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(varm_unit_tests PRIVATE VARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The CLI that run_cli.cpp runs is built before the tests link. With Ninja as a
# file the link depends on: add_dependencies would hold every test object back
# until the core, io and CLI are linked (one core idle meanwhile).
if(CMAKE_GENERATOR MATCHES "Ninja")
  set_property(TARGET varm_unit_tests APPEND PROPERTY LINK_DEPENDS $<TARGET_FILE:varm_cli>)
else()
  add_dependencies(varm_unit_tests varm_cli)
endif()
varm_compile_setup(varm_unit_tests <gtest/gtest.h> <Eigen/Dense> <Eigen/StdVector> <cmath> <random>
                   <sstream> <string> <vector>)
# VARM_TEST_OPTIMIZE: the test files' own optimisation, after the build
# type's (scripts/go: -O0 in the ASan build, where a batch of test files
# compiled in 30 CPU-s at -O0 against 85 at -O1). The library archives are
# then linked whole before the test objects: the linker keeps the first copy
# of a template that both instantiate (Eigen's), and the core must run its
# own optimised copies, not the tests' (without this, spatial planner tests
# took 8 times as long).
set(VARM_TEST_OPTIMIZE "" CACHE STRING "Optimisation flags of the test files alone (e.g. -O0)")
if(VARM_TEST_OPTIMIZE)
  target_compile_options(varm_unit_tests PRIVATE ${VARM_TEST_OPTIMIZE})
  target_link_options(varm_unit_tests PRIVATE
    "SHELL:-Wl,--whole-archive $<TARGET_FILE:varm_io_run> $<TARGET_FILE:varm_io_write> $<TARGET_FILE:varm_io_read> $<TARGET_FILE:varm> -Wl,--no-whole-archive")
endif()
# PRE_TEST: the list of tests is read when ctest starts, not at every link.
gtest_discover_tests(varm_unit_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)

# Everything ctest runs: `cmake --build build --target varm_tests` (scripts/go test).
add_custom_target(varm_tests)
add_dependencies(varm_tests varm_unit_tests varm_cli)
if(TARGET varm_ik_bench)
  add_dependencies(varm_tests varm_ik_bench)  # bench.ik_targets_smoke (bench/CMakeLists.txt)
endif()

# The 3D viewer in headless Chromium (exit 77: no chromium, skipped unless VARM_REQUIRE_BROWSER).
add_test(NAME browser.viewer_in_chromium
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/browser/viewer_in_chromium.sh $<TARGET_FILE:varm_cli>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(browser.viewer_in_chromium PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 240 COST 500)
# The planar canvas and the 3D viewer play a timed trajectory at its times (`varm plan --trajectory --html`).
add_test(NAME browser.plan_trajectory_in_chromium
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/browser/plan_trajectory_in_chromium.sh $<TARGET_FILE:varm_cli>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser_trajectory)
set_tests_properties(browser.plan_trajectory_in_chromium PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 400 COST 800)

# The io layers (read < write < run): no #include against their order.
add_test(NAME io_layers COMMAND ${CMAKE_COMMAND} -DVARM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                                -P ${PROJECT_SOURCE_DIR}/cmake/check_io_layers.cmake)
