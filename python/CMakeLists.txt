# The Python module varm (pybind11): build/python/varm/ is an importable
# package (PYTHONPATH=build/python), with the compiled varm._varm next to
# python/varm/*.py and the type stubs.
# Debian's Python 3 (python3-dev; numpy, pytest from Debian), not another
# python3 that comes first on PATH (pyenv): the module is built for one ABI.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

file(GLOB VARM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no -flto (gcc LTO objects cannot be linked by lld, which CMakeLists.txt picks).
pybind11_add_module(varm_python MODULE NO_EXTRAS ${VARM_PYTHON_SOURCES})
# Two batches of three files: pybind11, Eigen and numpy parsed twice, not six
# times (measured: 74 CPU-s against 115), and both cores still busy.
if(VARM_UNITY)
  set_target_properties(varm_python PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 3)
endif()
set(VARM_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/varm)
set_target_properties(varm_python PROPERTIES OUTPUT_NAME _varm LIBRARY_OUTPUT_DIRECTORY ${VARM_PYTHON_PACKAGE})
target_link_libraries(varm_python PRIVATE varm_io)
target_compile_definitions(varm_python PRIVATE VARM_VERSION="${PROJECT_VERSION}")
# g++ 12 at -O3 sees pybind11's Eigen caster move a fixed-size Eigen matrix that
# it has just loaded as "maybe uninitialized" (a false positive inside pybind11/eigen).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(varm_python PRIVATE -Wno-maybe-uninitialized)
endif()

# The package's Python files, copied next to the module (again whenever they change).
file(GLOB VARM_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/varm/*)
foreach(f ${VARM_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${VARM_PYTHON_PACKAGE}/${name} COPYONLY)
endforeach()

# pytest, one CTest test per file (so that ctest -j runs them side by side):
# the module from this build, the CLI to compare with, the repository's scenarios.
if(VARM_BUILD_TESTS)
  file(GLOB VARM_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${VARM_PYTHON_TESTS})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python.${name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t})
    set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;VARM_EXECUTABLE=$<TARGET_FILE:varm_cli>;VARM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  # The longest tests start first (COST orders a run without earlier timings, as on
  # a fresh clone): test_batch (100 s, much of it waiting for worker processes and a
  # Dask cluster) would otherwise start last and run alone at the end.
  if(TEST python.test_batch)
    set_tests_properties(python.test_batch PROPERTIES COST 1000)
  endif()
  add_dependencies(varm_tests varm_python)
endif()
