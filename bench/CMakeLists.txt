find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(fcl REQUIRED)  # the peer of bench_arm_collision.cpp

# One executable: bench/main.cpp and every bench/bench_*.cpp, side by side with the peers.
file(GLOB VARM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(varm_bench main.cpp ${VARM_BENCH_SOURCES})
# The sample arms and the allocation counter: the tests' objects when the tests are built.
if(VARM_BUILD_TESTS)
  target_link_libraries(varm_bench PRIVATE varm_test_support)
else()
  target_sources(varm_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/sample_arms.cpp
                                    ${PROJECT_SOURCE_DIR}/tests/support/alloc_counter.cpp)
endif()
target_link_libraries(varm_bench PRIVATE varm_io benchmark::benchmark ${orocos_kdl_LIBRARIES} fcl)
target_include_directories(varm_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(varm_bench PRIVATE VARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Unity batches as the tests (file-local names are distinct across bench/*.cpp); no precompiled
# header: the benchmark, KDL and FCL headers differ from file to file.
varm_compile_setup(varm_bench)

# IK to reachable pose targets against KDL's NR_JL (TRAC-IK's protocol): success rates and time
# distributions, not a Google Benchmark microbenchmark, so an executable of its own (bench/ik_run).
add_executable(varm_ik_bench ik_bench.cpp ik_targets.cpp)
target_link_libraries(varm_ik_bench PRIVATE varm_io CLI11::CLI11 ${orocos_kdl_LIBRARIES})
target_include_directories(varm_ik_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(varm_ik_bench PRIVATE VARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(VARM_BUILD_TESTS)
  # 100 targets per arm: no speed assertion; exit 1 when a solved answer fails its independent check.
  enable_testing()
  add_test(NAME bench.ik_targets_smoke COMMAND varm_ik_bench --targets 100)
  set_tests_properties(bench.ik_targets_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()
