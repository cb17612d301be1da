cmake_minimum_required(VERSION 3.16)
project(varm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VARM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VARM_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(VARM_WERROR "Treat warnings as errors" OFF)
option(VARM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VARM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang++ and VARM_SANITIZE)" OFF)
option(VARM_PYTHON "Build the Python module (python/, pybind11)" OFF)
if(VARM_PYTHON)
  # The static libraries end up in a shared module.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
# Parsing gtest and Eigen is a third to a half of compiling a test file; the
# core (Eigen) and the tests precompile them. Measured: a precompiled header did
# not pay for varm_io (json, yaml-cpp) or the CLI (CLI11), so they have none.
# -DVARM_UNITY=OFF -DVARM_PCH=OFF compiles every file with only its own
# #includes; VARM_HEADER_CHECK checks each header alone.
option(VARM_PCH "Precompile the heavy third-party headers" ON)
# Unity build: each target's sources compiled in batches of up to 8 files, so
# that Eigen, yaml-cpp, json, CLI11 and gtest are instantiated once per batch.
# Measured (clang, ASan): core 140 -> 91 CPU-s, io 70 -> 33, CLI 80 -> 26.
# Sources therefore keep file-local names distinct.
option(VARM_UNITY "Compile each target's sources in batches (unity build)" ON)

# The compile speed-ups of one target: unity batches and a precompiled header
# of the given third-party headers.
function(varm_compile_setup target)
  if(VARM_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
  if(VARM_PCH AND ARGN)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# lld when installed (scripts/go installs it with clang): measured on the ASan
# CLI, 0.27 CPU-s against 1.29 with ld.bfd; g++ and clang both take -fuse-ld=lld.
option(VARM_LLD "Link with lld when it is installed" ON)
if(VARM_LLD AND CMAKE_VERSION VERSION_GREATER_EQUAL 3.18)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld VARM_HAS_LLD)
  if(VARM_HAS_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(VARM_WERROR)
  add_compile_options(-Werror)
endif()
if(VARM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(VARM_SANITIZE=1)
endif()
if(VARM_BUILD_FUZZERS)
  if(NOT VARM_SANITIZE OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VARM_BUILD_FUZZERS needs clang++ (libFuzzer) and VARM_SANITIZE=ON (the fuzz targets are built in the ASan build)")
  endif()
endif()
if(VARM_SANITIZE)
  # Under -fsanitize=address Eigen (Memory.h) stops trusting malloc's alignment
  # and switches to its own "handmade" aligned malloc (pointer moved past a
  # header). Debian's prebuilt libompl and liborocos-kdl are compiled with plain
  # malloc/free; when one side allocates an Eigen buffer and the other frees it,
  # ASan reports a false bad-free. ASan's (and glibc's) malloc returns 16-byte
  # aligned blocks on x86_64, which is all Eigen needs without AVX
  # (EIGEN_DEFAULT_ALIGN_BYTES 16; checked below). In Debug builds Eigen asserts
  # the alignment of every heap block it gets.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(VARM_SANITIZE)
  # EIGEN_MALLOC_ALREADY_ALIGNED=1 (above) is only sound when Eigen wants no
  # more than malloc's 16 bytes (no -mavx/-march=native in the flags).
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_INCLUDES ${EIGEN3_INCLUDE_DIRS})
  set(CMAKE_REQUIRED_DEFINITIONS -DEIGEN_MALLOC_ALREADY_ALIGNED=1)
  check_cxx_source_compiles([[
    #include <Eigen/Core>
    static_assert(EIGEN_DEFAULT_ALIGN_BYTES <= 16, "Eigen wants more than malloc's alignment");
    int main() { return 0; }]] VARM_EIGEN_ALIGN_16)
  unset(CMAKE_REQUIRED_INCLUDES)
  unset(CMAKE_REQUIRED_DEFINITIONS)
  if(NOT VARM_EIGEN_ALIGN_16)
    message(FATAL_ERROR "Eigen's alignment exceeds 16 bytes with these flags; "
                        "EIGEN_MALLOC_ALREADY_ALIGNED=1 would be wrong (drop -mavx/-march=native)")
  endif()
endif()
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ompl REQUIRED)  # Debian: /usr/share/ompl/cmake/omplConfig.cmake (OMPL_INCLUDE_DIRS, OMPL_LIBRARIES)
find_package(fcl 0.7 REQUIRED)  # Debian libfcl-dev: target fcl (meshes in geometry/shapes.cpp)
find_package(assimp REQUIRED)   # Debian libassimp-dev: target assimp::assimp (io/read/mesh_io.cpp)
find_package(urdfdom REQUIRED)  # Debian liburdfdom-dev: urdfdom::urdfdom_model (io/read/urdf.cpp)
# TinyXML (Debian libtinyxml-dev, which liburdfdom-dev depends on): SRDF files
# (io/read/srdf.cpp), and io/read/urdf.cpp counts the <collision> elements as written.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

# Core: model, kinematics, solver, planner, simulation. Knows nothing of files.
# Laid out by subsystem; each depends only on the ones before it:
# model -> kinematics -> geometry, dynamics -> planning -> trajectory -> simulation (io and
# cli on top).
set(VARM_CORE_DIRS model kinematics geometry dynamics planning trajectory simulation)
set(VARM_CORE_GLOBS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
foreach(dir ${VARM_CORE_DIRS})
  list(APPEND VARM_CORE_GLOBS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp)
endforeach()
file(GLOB VARM_CORE_SOURCES CONFIGURE_DEPENDS ${VARM_CORE_GLOBS})
add_library(varm ${VARM_CORE_SOURCES})
add_library(varm::varm ALIAS varm)
target_include_directories(varm PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(varm PUBLIC Eigen3::Eigen)
# OMPL: only the global planner's source includes it (no OMPL type in a header).
target_include_directories(varm SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(varm PRIVATE ${OMPL_LIBRARIES})
# FCL: only geometry/shapes.cpp includes it (no FCL type in a header).
target_link_libraries(varm PRIVATE fcl)

varm_compile_setup(varm <Eigen/Dense> <Eigen/StdVector> <algorithm> <cmath> <string> <vector>)
# The sphere checker's kernels (src/geometry/sphere_kernel*.cpp): compiled alone
# (no unity batch, no precompiled header: the AVX2 one has flags of its own and
# must share no inline code with the rest), without fused multiply-adds so that
# both kernels round alike. Only the AVX2 kernel gets -mavx2 -mfma; sphere_check.cpp
# calls it when __builtin_cpu_supports("avx2") (never -march=native: CI machines differ).
set(VARM_SPHERE_KERNELS ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/sphere_kernel_scalar.cpp
                        ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/sphere_kernel_avx2.cpp)
set_source_files_properties(${VARM_SPHERE_KERNELS} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
                            SKIP_PRECOMPILE_HEADERS ON COMPILE_OPTIONS -ffp-contract=off)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64|i.86")
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/sphere_kernel_avx2.cpp APPEND PROPERTY
               COMPILE_OPTIONS -mavx2 -mfma)
endif()

# io: scenario files, results, pictures, in three layers (src/io/<layer>,
# include/varm/io/<layer>), each a library that links only the ones before it:
# read (scenario files and the other inputs, parsed and validated), write
# (results, pictures, OutputSet) and run (the commands as library calls, which
# the CLI and Python use). cmake/check_io_layers.cmake refuses an #include
# against that order (also the test io_layers). varm_io is all three.
include(cmake/check_io_layers.cmake)
foreach(layer read write run)
  file(GLOB VARM_IO_${layer}_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/${layer}/*.cpp)
  list(APPEND VARM_IO_SOURCES ${VARM_IO_${layer}_SOURCES})
  add_library(varm_io_${layer} ${VARM_IO_${layer}_SOURCES})
  varm_compile_setup(varm_io_${layer})
endforeach()
target_link_libraries(varm_io_read PUBLIC varm yaml-cpp nlohmann_json::nlohmann_json)
# Mesh files (io/read/mesh_io.cpp) and URDF arms (io/read/urdf.cpp); no assimp or urdfdom type in a header.
target_link_libraries(varm_io_read PRIVATE assimp::assimp urdfdom::urdfdom_model PkgConfig::TINYXML)
target_link_libraries(varm_io_write PUBLIC varm_io_read)
target_link_libraries(varm_io_write PRIVATE PkgConfig::TINYXML)  # SRDF files (io/write/srdf_writer.cpp)
target_link_libraries(varm_io_run PUBLIC varm_io_write)
add_library(varm_io INTERFACE)
add_library(varm::io ALIAS varm_io)
target_link_libraries(varm_io INTERFACE varm_io_run)
include(cmake/three_js.cmake)  # the 3D viewer's three.js, embedded

# The command line.
file(GLOB VARM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(varm_cli ${VARM_CLI_SOURCES})
set_target_properties(varm_cli PROPERTIES OUTPUT_NAME varm)
target_link_libraries(varm_cli PRIVATE varm_io CLI11::CLI11)
varm_compile_setup(varm_cli)
# bench-scenes --arm finds robots/ here when neither the current folder nor the
# executable's has it (src/cli/bench_scenes_command.cpp).
target_compile_definitions(varm_cli PRIVATE VARM_ROBOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/robots")

# Each header of include/varm compiled alone (a .cpp per header that includes
# only it): the unity batches and the precompiled headers would hide an
# #include a header lacks. Headers that include an Eigen module themselves get
# <Eigen/Core> precompiled (it is most of their parse and hides nothing they do
# not include anyway); the others are compiled with nothing before them.
option(VARM_HEADER_CHECK "Compile each public header on its own (targets varm_header_check*)" OFF)
if(VARM_HEADER_CHECK)
  file(GLOB_RECURSE VARM_HEADERS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/include
       ${CMAKE_CURRENT_SOURCE_DIR}/include/varm/*.hpp)
  set(VARM_HEADER_CHECK_EIGEN)
  set(VARM_HEADER_CHECK_PLAIN)
  foreach(h ${VARM_HEADERS})
    string(REPLACE "/" "__" name ${h})
    set(f ${CMAKE_CURRENT_BINARY_DIR}/header_check/${name}.cpp)
    if(NOT EXISTS ${f})
      file(WRITE ${f} "#include \"${h}\"\n")
    endif()
    file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/${h} eigen REGEX "^#include <Eigen/")
    if(eigen)
      list(APPEND VARM_HEADER_CHECK_EIGEN ${f})
    else()
      list(APPEND VARM_HEADER_CHECK_PLAIN ${f})
    endif()
  endforeach()
  foreach(group EIGEN PLAIN)
    string(TOLOWER ${group} suffix)
    set(t varm_header_check_${suffix})
    add_library(${t} OBJECT ${VARM_HEADER_CHECK_${group}})
    target_link_libraries(${t} PRIVATE varm_io)  # the include directories of all headers
    target_compile_options(${t} PRIVATE -O0 -g0)  # parsing is the check: no code worth optimising
  endforeach()
  target_precompile_headers(varm_header_check_eigen PRIVATE <Eigen/Core>)
endif()

# bench before tests: Ninja starts ready objects in the order they are
# written, and the benchmarks' heaviest batch (80 s of g++ -O3), started last,
# ran alone at the end of the Release build.
if(VARM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(VARM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VARM_PYTHON)
  add_subdirectory(python)
endif()
if(VARM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
