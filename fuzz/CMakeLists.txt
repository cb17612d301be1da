# libFuzzer targets (clang only): the scenario loader and the solve request.
# Configure with CMAKE_CXX_COMPILER=clang++ -DVARM_BUILD_FUZZERS=ON; run with fuzz/run.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VARM_BUILD_FUZZERS needs clang++ (libFuzzer), found ${CMAKE_CXX_COMPILER_ID}")
endif()

set(VARM_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
# Everything the targets reach is instrumented for coverage and checked.
target_compile_options(varm PRIVATE ${VARM_FUZZ_FLAGS})
target_compile_options(varm_io PRIVATE ${VARM_FUZZ_FLAGS})

foreach(t fuzz_scenario fuzz_solve_request)
  add_executable(${t} ${t}.cpp)
  target_compile_options(${t} PRIVATE ${VARM_FUZZ_FLAGS})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${t} PRIVATE varm_io)
endforeach()
