// bench-plan's batch mode (src/cli/bench_batch.cpp): --jobs gives a serial run's records apart
// from times, a header line first; --resume drops a cut last line and runs the rest, refuses a
// file of another batch naming the field; --resume needs a --jsonl file.

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

namespace varm {
namespace {

std::vector<nlohmann::json> lines_of(const std::string& path) {
  std::istringstream in(test::read_text(path));
  std::vector<nlohmann::json> out;
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

// A record without the entries that measure time, and without task and seed.
nlohmann::json untimed(nlohmann::json j) {
  for (const char* k : {"time_ms", "goal_ms", "time_without_goals_ms", "late", "task", "seed"}) j.erase(k);
  return j;
}

struct Batch {
  std::string dir, scenes;
  std::vector<std::string> args;
};

Batch make_batch() {
  Batch b;
  b.dir = test::temp_dir();
  b.scenes = b.dir + "/scenes";
  EXPECT_EQ(test::run_varm({"bench-scenes", b.scenes, "--per-family", "1", "--seed", "3",
                            "--families", "wall,passage"}).exit_code, 0);
  b.args = {"bench-plan", b.scenes, "--planners", "local,varm_rrt_connect", "--runs", "2", "--time-limit", "10"};
  return b;
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST(BenchBatch, JobsGiveTheSerialRecordsAfterAHeaderAndTheSameTable) {
  const Batch b = make_batch();
  const test::CliRun serial = test::run_varm(with(b.args, {"--jsonl", b.dir + "/serial.jsonl"}));
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  const test::CliRun jobs = test::run_varm(with(b.args, {"--jobs", "2", "--jsonl", b.dir + "/jobs.jsonl"}));
  ASSERT_EQ(jobs.exit_code, 0) << jobs.err;
  const std::vector<nlohmann::json> s = lines_of(b.dir + "/serial.jsonl"), j = lines_of(b.dir + "/jobs.jsonl");
  ASSERT_EQ(s.size(), 8u);
  ASSERT_EQ(j.size(), 9u);
  EXPECT_EQ(j[0]["varm_batch"], 1);
  EXPECT_EQ(j[0]["tasks"], 8);
  std::map<size_t, nlohmann::json> by_task;
  for (size_t i = 1; i < j.size(); ++i) by_task[j[i]["task"].get<size_t>()] = j[i];
  ASSERT_EQ(by_task.size(), 8u);  // every task once
  for (size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(by_task[k]["seed"], 1 + (k / 2) % 2) << k;
    EXPECT_EQ(untimed(by_task[k]), untimed(s[k])) << k;
  }
  // The same table but for the time columns: the same rows.
  std::istringstream a(serial.out), c(jobs.out);
  std::string la, lc;
  int rows = 0;
  while (std::getline(a, la) && std::getline(c, lc)) {
    EXPECT_EQ(la.substr(0, la.find("| ", 2)), lc.substr(0, lc.find("| ", 2)));
    ++rows;
  }
  EXPECT_GT(rows, 2);
}

TEST(BenchBatch, ResumeDropsACutLineRunsTheRestAndRefusesAnotherBatch) {
  const Batch b = make_batch();
  const std::string out = b.dir + "/runs.jsonl";
  ASSERT_EQ(test::run_varm(with(b.args, {"--jobs", "2", "--jsonl", out})).exit_code, 0);
  const std::vector<nlohmann::json> all = lines_of(out);
  // Cut after the header and 3 records, in the middle of the 4th.
  std::istringstream in(test::read_text(out));
  std::string kept, line;
  for (int i = 0; i < 4 && std::getline(in, line); ++i) kept += line + "\n";
  std::getline(in, line);
  std::ofstream(out, std::ios::trunc) << kept << line.substr(0, line.size() / 2);
  const test::CliRun r = test::run_varm(with(b.args, {"--jobs", "2", "--resume", "--jsonl", out}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<nlohmann::json> resumed = lines_of(out);
  ASSERT_EQ(resumed.size(), all.size());
  std::map<size_t, nlohmann::json> a, c;
  for (size_t i = 1; i < all.size(); ++i) a[all[i]["task"].get<size_t>()] = untimed(all[i]);
  for (size_t i = 1; i < resumed.size(); ++i) c[resumed[i]["task"].get<size_t>()] = untimed(resumed[i]);
  EXPECT_EQ(a, c);
  // Another seed: another batch, refused, the file untouched.
  const std::string before = test::read_text(out);
  const test::CliRun other = test::run_varm(with(b.args, {"--seed", "5", "--resume", "--jsonl", out}));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("another batch"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("seed"), std::string::npos) << other.err;
  EXPECT_EQ(test::read_text(out), before);
  // A file that is not a batch's.
  const std::string plain = b.dir + "/plain.jsonl";
  std::ofstream(plain) << "{\"scene\": \"x\"}\n";
  EXPECT_EQ(test::run_varm(with(b.args, {"--resume", "--jsonl", plain})).exit_code, 2);
}

TEST(BenchBatch, ResumeNeedsAJsonlFile) {
  const Batch b = make_batch();
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--resume"},
                                               std::vector<std::string>{"--resume", "--jsonl", "-"}}) {
    const test::CliRun r = test::run_varm(with(b.args, extra));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace varm
