# Included after varm_io_write is defined (CMakeLists.txt).
# The 3D viewer's three.js (third_party/three, committed: the build needs no
# npm) and its licence, embedded as text (io/write/viewer3d.cpp).
set(VARM_THREE_CPP ${PROJECT_BINARY_DIR}/generated/three_js.cpp)
set(VARM_THREE_FILES ${PROJECT_SOURCE_DIR}/third_party/three/three.min.js
                     ${PROJECT_SOURCE_DIR}/third_party/three/LICENSE)
add_custom_command(OUTPUT ${VARM_THREE_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${VARM_THREE_CPP} -DNAMESPACE=varm::io::embedded -DNAMES=three_js,three_license
          "-DFILES=${PROJECT_SOURCE_DIR}/third_party/three/three.min.js,${PROJECT_SOURCE_DIR}/third_party/three/LICENSE"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${VARM_THREE_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding three.js for the 3D viewer")
# A target of its own without dependencies: a custom command in varm_io would
# wait for varm_io's dependencies (the whole core), and every object that
# includes varm_io's headers would wait for it.
add_library(varm_three_js OBJECT ${VARM_THREE_CPP})
target_sources(varm_io_write PRIVATE $<TARGET_OBJECTS:varm_three_js>)
