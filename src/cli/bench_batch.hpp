#pragma once
// bench-plan's batch mode (--jobs N, --scheduler ADDRESS, --resume; docs/BATCH.md): the runs
// ("tasks", numbered as the serial loop takes them) go to worker processes, `varm bench-plan
// ... --worker` (the same arguments: a worker reads the same scenes), started here or by the
// Dask driver `python3 -m varm._dask_bench bench-plan`; each finished run is one JSON line of --jsonl,
// written whole as it comes, after a header line that names the batch.

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "varm/io/write/bench_report.hpp"

namespace varm::cli {

struct BatchSettings {
  int jobs = 1;               ///< local worker processes (without a scheduler)
  std::string scheduler;      ///< a Dask scheduler's address; empty: local processes
  bool resume = false;        ///< keep the lines of `jsonl` that belong to this batch, run the rest
  std::string jsonl;          ///< the JSON-lines file; "-" standard output; empty: none
  std::vector<std::string> worker_args;  ///< a worker's arguments after the executable (with --worker)
  nlohmann::json header;      ///< the batch's identity (every field compared on --resume)
  size_t tasks = 0;
  /// Task k's record fields the parent knows (scene, family, planner, seed, bound...), for a
  /// task that could not run (its worker died MAX_ATTEMPTS times).
  std::function<io::BenchRecord(size_t)> describe;
  std::function<unsigned(size_t)> seed_of;
  std::function<void(size_t done, size_t total)> progress;
};

/// Runs every task that `jsonl` does not hold yet; returns the records of every task (those of
/// the file's earlier lines too), in task order. InputError for an --resume file of another
/// batch (naming what differs) or a scheduler that does not answer.
std::vector<io::BenchRecord> run_batch(const BatchSettings& settings);

/// The worker's loop: task numbers on standard input, one per line; each task's JSON line
/// (`run(k)`, or its error) on standard output, flushed. Returns 0 at the end of the input.
int run_worker(size_t tasks, const std::function<io::BenchRecord(size_t)>& run,
               const std::function<unsigned(size_t)>& seed_of);

/// A record from its JSON line (bench_record_json's keys; "status": "error" lines too).
io::BenchRecord bench_record_from_json(const nlohmann::json& j);

}  // namespace varm::cli
