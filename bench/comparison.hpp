#pragma once
// Side-by-side benchmarks: every comparison registers "<comparison>|ours" and
// one "<comparison>|<peer>" per peer; bench/run pairs them by name.

#include <string>

#include <benchmark/benchmark.h>

#include "support/alloc_counter.hpp"

namespace varm::bench {

template <typename F>
benchmark::internal::Benchmark* compare(const std::string& comparison, const std::string& who, F f) {
  return benchmark::RegisterBenchmark((comparison + "|" + who).c_str(), f);
}

/// Reports heap allocations per iteration of `body` (measured on one extra run).
template <typename F>
void count_allocations(benchmark::State& state, F&& body) {
  test::AllocationCounter counter;
  body();
  state.counters["allocs"] = static_cast<double>(counter.count());
}

/// Times `run` (one iteration each) and then counts its heap allocations.
template <typename F>
void time_and_count(benchmark::State& state, F&& run) {
  for (auto _ : state) {
    run();
    benchmark::ClobberMemory();
  }
  count_allocations(state, run);
}

}  // namespace varm::bench
