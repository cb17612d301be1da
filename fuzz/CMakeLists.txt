# libFuzzer targets: the scenario loader and the solve request. Built in the
# ASan build (clang++, -DVARM_SANITIZE=ON -DVARM_BUILD_FUZZERS=ON, see
# scripts/go); run them with fuzz/run.
#
# libFuzzer's coverage (-fsanitize=fuzzer-no-link) stays off the core and io
# that the tests run: with it on the whole ASan build, 126 ASan tests took 1.9
# times as long in all as without (up to 2.8 times; trace-cmp on every
# comparison). The targets link the ASan build's core (`varm`) and a copy of
# the io files they reach (the YAML, URDF, SRDF and MoveIt readers, the solve
# request), compiled with coverage: the readers are what is fuzzed, and a copy
# of the core as well cost 135 CPU-s of the CI's build. If they ever need more
# of io, the link fails and fuzz/run rebuilds with all of io
# (-DVARM_FUZZ_ALL_SOURCES=ON) and says so: then add the file here.
option(VARM_FUZZ_ALL_SOURCES "Link the fuzz targets against a copy of all of io" OFF)
set(VARM_FUZZ_SOURCES
  src/io/read/model_io.cpp src/io/read/obstacles_io.cpp src/io/read/scenario.cpp src/io/run/solve_request.cpp
  src/io/read/solver_io.cpp src/io/read/yaml_fields.cpp src/io/read/urdf.cpp src/io/read/srdf.cpp
  # MoveIt problems (scenario.cpp) and arm.attached (model_io.cpp)
  src/io/read/moveit_scene.cpp src/io/read/moveit_request.cpp src/io/read/moveit_problem.cpp src/io/read/shapes_io.cpp src/io/read/mesh_io.cpp
  # simulation.follow: the trajectory file, validated as the follower takes it
  src/io/read/trajectory_file.cpp
  src/io/read/planner_io.cpp src/io/read/simulation_io.cpp src/io/read/scenario_checks.cpp src/io/write/svg.cpp
  # goals (scenario.cpp)
  src/io/read/goal_io.cpp src/io/read/options_io.cpp
  # limits: and trajectory: (scenario.cpp)
  src/io/read/trajectory_io.cpp
  # moving obstacles (velocity:, path:) and controller: (scenario.cpp)
  src/io/read/motion_io.cpp src/io/read/controller_io.cpp)

set(srcs)
if(VARM_FUZZ_ALL_SOURCES)
  set(srcs ${VARM_IO_SOURCES} $<TARGET_OBJECTS:varm_three_js>)
else()
  foreach(f ${VARM_FUZZ_SOURCES})
    if(EXISTS ${PROJECT_SOURCE_DIR}/${f})  # a file gone: the link says what is missing
      list(APPEND srcs ${PROJECT_SOURCE_DIR}/${f})
    endif()
  endforeach()
endif()
add_library(varm_fuzz_lib STATIC ${srcs})
target_include_directories(varm_fuzz_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(varm_fuzz_lib SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(varm_fuzz_lib PUBLIC varm Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json
                      PRIVATE urdfdom::urdfdom_model PkgConfig::TINYXML fcl assimp::assimp ${OMPL_LIBRARIES})
# -O0 by default: CI fuzzes for a minute, so the copy's compile time
# weighs more than its speed; a long campaign can configure -O1.
set(VARM_FUZZ_OPTIMIZE "-O0" CACHE STRING "Optimisation of the fuzz targets' copy of the sources")
target_compile_options(varm_fuzz_lib PRIVATE -fsanitize=fuzzer-no-link ${VARM_FUZZ_OPTIMIZE})
varm_compile_setup(varm_fuzz_lib <Eigen/Dense> <Eigen/StdVector> <algorithm> <cmath> <string> <vector>)

foreach(t fuzz_scenario fuzz_solve_request)
  add_executable(${t} ${t}.cpp)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${t} PRIVATE varm_fuzz_lib)
endforeach()
