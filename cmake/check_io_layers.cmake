# The layers of io (CMakeLists.txt): read/ includes nothing of write/ or run/,
# write/ nothing of run/. Run at configure time and as the test io_layers:
#   cmake -DVARM_SOURCE_DIR=<repository> -P cmake/check_io_layers.cmake
if(NOT VARM_SOURCE_DIR)
  set(VARM_SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR}/..)
endif()
set(VARM_IO_LAYER_ERRORS "")
foreach(pair "read;write|run" "write;run")
  list(GET pair 0 layer)
  list(GET pair 1 above)
  file(GLOB_RECURSE files ${VARM_SOURCE_DIR}/include/varm/io/${layer}/*.hpp ${VARM_SOURCE_DIR}/src/io/${layer}/*.hpp
       ${VARM_SOURCE_DIR}/src/io/${layer}/*.cpp)
  foreach(f ${files})
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<](varm/io/|\\.\\./)(${above})/")
    foreach(l ${lines})
      file(RELATIVE_PATH rel ${VARM_SOURCE_DIR} ${f})
      string(APPEND VARM_IO_LAYER_ERRORS "\n  ${rel}: ${l}")
    endforeach()
  endforeach()
endforeach()
if(VARM_IO_LAYER_ERRORS)
  message(FATAL_ERROR "io layers: read/ may include nothing of write/ or run/, write/ nothing of run/:${VARM_IO_LAYER_ERRORS}")
endif()
