find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

add_executable(varm_bench bench_kinematics.cpp)
target_link_libraries(varm_bench PRIVATE varm benchmark::benchmark ${orocos_kdl_LIBRARIES})
target_include_directories(varm_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/tests)
