# libFuzzer targets: the scenario loader and the solve request. Built in the
# ASan build (clang++, -DVARM_SANITIZE=ON -DVARM_BUILD_FUZZERS=ON, see
# scripts/go), which then compiles everything with -fsanitize=fuzzer-no-link
# (CMakeLists.txt): the targets link its varm_io. Run them with fuzz/run.
foreach(t fuzz_scenario fuzz_solve_request)
  add_executable(${t} ${t}.cpp)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${t} PRIVATE varm_io)
endforeach()
