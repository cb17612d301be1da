# libFuzzer targets (clang only): the scenario loader and the solve request.
# Configure with CMAKE_CXX_COMPILER=clang++ -DVARM_BUILD_FUZZERS=ON; run with fuzz/run.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VARM_BUILD_FUZZERS needs clang++ (libFuzzer), found ${CMAKE_CXX_COMPILER_ID}")
endif()

set(VARM_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)

# The targets reach only a few of src/'s files (the model, kinematics and IK,
# the YAML readers); compiling the rest (the planners, dynamics, OMPL, the
# writers) under clang + ASan + UBSan + coverage was most of the fuzz build.
# So by default the targets link a library of just the files below. If they
# ever need more, the link fails and fuzz/run rebuilds against the whole core
# and io (-DVARM_FUZZ_ALL_SOURCES=ON) and says so: then add the file here.
option(VARM_FUZZ_ALL_SOURCES "Link the fuzz targets against all of varm and varm_io" OFF)
set(VARM_FUZZ_SOURCES
  src/model/chain.cpp src/geometry/collision.cpp src/geometry/arm_collision.cpp src/geometry/shapes.cpp src/error.cpp src/kinematics/inverse_kinematics.cpp src/kinematics/kinematics.cpp src/geometry/obstacles.cpp
  src/model/virtual_arms.cpp src/io/model_io.cpp src/io/obstacles_io.cpp src/io/scenario.cpp src/io/solve_request.cpp
  src/io/solver_io.cpp src/io/yaml_fields.cpp src/io/urdf.cpp
  # planner: and simulation: blocks (fuzz_scenario reads them as plan and simulate do)
  src/planning/planner.cpp src/planning/world.cpp src/planning/path_check.cpp src/dynamics/dynamics.cpp src/dynamics/pd_control.cpp src/simulation/simulation.cpp
  src/io/planner_io.cpp src/io/simulation_io.cpp src/io/scenario_checks.cpp src/io/svg.cpp)

if(VARM_FUZZ_ALL_SOURCES)
  # Everything the targets reach is instrumented for coverage and checked.
  target_compile_options(varm PRIVATE ${VARM_FUZZ_FLAGS})
  target_compile_options(varm_io PRIVATE ${VARM_FUZZ_FLAGS})
  set(VARM_FUZZ_LIBRARIES varm_io)
else()
  set(srcs)
  foreach(f ${VARM_FUZZ_SOURCES})
    if(EXISTS ${PROJECT_SOURCE_DIR}/${f})  # a file gone: the link says what is missing
      list(APPEND srcs ${PROJECT_SOURCE_DIR}/${f})
    endif()
  endforeach()
  add_library(varm_fuzz_lib STATIC ${srcs})
  target_include_directories(varm_fuzz_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(varm_fuzz_lib PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json urdfdom::urdfdom_model fcl)
  target_compile_options(varm_fuzz_lib PRIVATE ${VARM_FUZZ_FLAGS})
  set(VARM_FUZZ_LIBRARIES varm_fuzz_lib)
endif()

foreach(t fuzz_scenario fuzz_solve_request)
  add_executable(${t} ${t}.cpp)
  target_compile_options(${t} PRIVATE ${VARM_FUZZ_FLAGS})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${t} PRIVATE ${VARM_FUZZ_LIBRARIES})
endforeach()
