// bench-plan's batch mode: worker processes, the JSON-lines file and its resumption.

#include "bench_batch.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

#include "varm/error.hpp"
#include "varm/io/write/output.hpp"

extern char** environ;

namespace varm::cli {
namespace {

using nlohmann::json;

constexpr int kMaxAttempts = 3;  // a task whose worker dies this many times is an error record

double number_or_nan(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : std::nan("");
}

// Writes all of `text` to `fd` (a short write goes on where it stopped); OutputError when it cannot.
void write_all(int fd, const std::string& text, const std::string& what) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw io::OutputError(what + ": " + std::strerror(errno));
    done += static_cast<size_t>(n);
  }
}

// A child process with its standard input and output on pipes (stderr shared).
struct Child {
  pid_t pid = -1;
  int in = -1, out = -1;
  std::string buffer;           // output not yet ended by a newline
  std::optional<size_t> task;   // the task it runs (local workers)
};

Child spawn(const std::string& exe, const std::vector<std::string>& args) {
  int to[2], from[2];
  if (::pipe2(to, O_CLOEXEC) != 0 || ::pipe2(from, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("bench-plan: pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, to[0], 0);
  posix_spawn_file_actions_adddup2(&actions, from[1], 1);
  std::vector<std::string> argv_s = {exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  Child c;
  const int err = exe.find('/') == std::string::npos
                      ? posix_spawnp(&c.pid, exe.c_str(), &actions, nullptr, argv.data(), environ)
                      : posix_spawn(&c.pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(to[0]);
  ::close(from[1]);
  if (err != 0) {
    ::close(to[1]);
    ::close(from[0]);
    throw InputError("--scheduler", "a program to run the batch (" + exe + ")", std::strerror(err));
  }
  c.in = to[1];
  c.out = from[0];
  return c;
}

int reap(Child& c) {
  if (c.in >= 0) ::close(c.in);
  if (c.out >= 0) ::close(c.out);
  c.in = c.out = -1;
  int status = 0;
  while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// Sends a task; false when the child is gone (its end of the pipe closed).
bool send_task(Child& c, size_t k) {
  const std::string line = std::to_string(k) + "\n";
  return ::write(c.in, line.data(), line.size()) == static_cast<ssize_t>(line.size());
}

// The lines of the --jsonl file kept on --resume: the task records, the file cut after the
// last whole valid line (a kill's half line is dropped, its task runs again).
void resume_from(const BatchSettings& s, std::vector<std::optional<io::BenchRecord>>& records) {
  std::ifstream in(s.jsonl, std::ios::binary);
  if (!in) return;  // nothing yet: a new batch
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  if (text.empty()) return;
  size_t good = 0;  // bytes of whole, valid lines
  for (size_t at = 0, line_no = 1; at < text.size(); ++line_no) {
    const size_t nl = text.find('\n', at);
    std::optional<json> j;
    if (nl != std::string::npos) {
      try {
        j = json::parse(text.substr(at, nl - at));
      } catch (const json::exception&) {
      }
    }
    const bool last = nl == std::string::npos || nl + 1 == text.size();
    if (line_no == 1) {
      if (!j || !j->is_object() || !j->contains("varm_batch"))
        throw InputError("--resume", "a --jsonl file that a bench-plan batch wrote (its first line a header)",
                         "\"" + s.jsonl + "\" without one");
      for (auto it = s.header.begin(); it != s.header.end(); ++it) {
        const auto t = j->find(it.key());
        if (t == j->end() || *t != it.value())
          throw InputError("--resume", "a --jsonl file of this batch (" + it.key() + " " + it.value().dump() + ")",
                           "\"" + s.jsonl + "\" of another batch, with " + it.key() + " " +
                               (t == j->end() ? std::string("missing") : t->dump()));
      }
    } else {
      const bool ok = j && j->is_object() && j->contains("task") && (*j)["task"].is_number_unsigned() &&
                      (*j)["task"].get<size_t>() < s.tasks;
      if (!ok) {
        if (!last)
          throw InputError("--resume", "a --jsonl file of whole task lines",
                           "\"" + s.jsonl + "\" line " + std::to_string(line_no) + ": not a task of this batch");
        break;  // a kill's half line: dropped, its task runs again
      }
      records[(*j)["task"].get<size_t>()] = bench_record_from_json(*j);
    }
    good = nl + 1;
    at = nl + 1;
  }
  if (good < text.size()) {
    std::error_code ec;
    std::filesystem::resize_file(s.jsonl, good, ec);
    if (ec) throw io::OutputError("--jsonl " + s.jsonl + ": " + ec.message());
  }
}

}  // namespace

io::BenchRecord bench_record_from_json(const json& j) {
  io::BenchRecord r;
  r.scene = j.value("scene", "");
  r.family = j.value("family", "");
  r.planner = j.value("planner", "");
  r.status = j.value("status", "");
  r.links = j.value("links", 0);
  r.obstacles = j.value("obstacles", 0);
  r.success = j.value("success", false);
  r.check_passed = j.value("check_passed", false);
  r.time_ms = number_or_nan(j, "time_ms");
  r.goal_ms = j.contains("goal_ms") && j["goal_ms"].is_number() ? j["goal_ms"].get<double>() : 0.0;
  r.time_limit_ms = j.contains("time_limit_ms") && j["time_limit_ms"].is_number() ? j["time_limit_ms"].get<double>() : 0.0;
  r.joint_length = number_or_nan(j, "joint_length");
  r.end_length = number_or_nan(j, "end_length");
  r.min_clearance = number_or_nan(j, "min_clearance");
  r.bound = number_or_nan(j, "bound_m");
  return r;
}

int run_worker(size_t tasks, const std::function<io::BenchRecord(size_t)>& run,
               const std::function<unsigned(size_t)>& seed_of) {
  std::string line;
  while (std::getline(std::cin, line)) {
    json j;
    size_t k = 0;
    try {
      const unsigned long long v = std::stoull(line);
      if (v >= tasks) throw std::out_of_range("task");
      k = static_cast<size_t>(v);
    } catch (const std::exception&) {
      std::cerr << "varm bench-plan --worker: not a task number below " << tasks << ": " << line << "\n";
      return 2;
    }
    try {
      j = json::parse(io::bench_record_json(run(k)));
    } catch (const std::exception& e) {  // one run's failure is its line, the batch goes on
      j = {{"status", "error"}, {"error", e.what()}, {"success", false}, {"check_passed", false}};
    }
    j["task"] = k;
    j["seed"] = seed_of(k);
    std::cout << j.dump() << "\n" << std::flush;
    if (!std::cout) return 3;
  }
  return 0;
}

std::vector<io::BenchRecord> run_batch(const BatchSettings& s) {
  std::vector<std::optional<io::BenchRecord>> records(s.tasks);
  const bool to_file = !s.jsonl.empty() && s.jsonl != "-";
  if (s.resume && to_file) resume_from(s, records);
  int out_fd = -1;
  bool fresh = false;
  if (to_file) {
    fresh = !s.resume || !std::filesystem::exists(s.jsonl) || std::filesystem::file_size(s.jsonl) == 0;
    out_fd = ::open(s.jsonl.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (fresh ? O_TRUNC : 0), 0644);
    if (out_fd < 0) throw io::OutputError("--jsonl " + s.jsonl + ": " + std::strerror(errno));
    if (fresh) write_all(out_fd, s.header.dump() + "\n", "--jsonl " + s.jsonl);
  } else if (s.jsonl == "-") {
    out_fd = 1;
    std::cout << std::flush;
    write_all(out_fd, s.header.dump() + "\n", "standard output");
  }
  std::deque<size_t> todo;
  size_t done = 0;
  for (size_t k = 0; k < s.tasks; ++k) {
    if (records[k])
      ++done;
    else
      todo.push_back(k);
  }
  std::vector<int> attempts(s.tasks, 0);

  // A finished task's line: written whole, then kept.
  auto finish = [&](size_t k, json j) {
    if (records[k]) return;  // a retried task that had finished after all
    io::BenchRecord known = s.describe(k);
    if (!j.contains("scene")) j["scene"] = known.scene;
    if (!j.contains("family")) j["family"] = known.family;
    if (!j.contains("planner")) j["planner"] = known.planner;
    j["task"] = k;
    j["seed"] = s.seed_of(k);
    if (out_fd >= 0) write_all(out_fd, j.dump() + "\n", "--jsonl " + s.jsonl);
    records[k] = bench_record_from_json(j);
    if (records[k]->status == "error") records[k]->bound = known.bound;
    if (s.progress) s.progress(++done, s.tasks);
  };

  ::signal(SIGPIPE, SIG_IGN);  // a worker gone: its pipe says so by EPIPE, not by killing us
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::vector<Child> children;
  const bool dask = !s.scheduler.empty();
  const char* py = std::getenv("VARM_PYTHON");
  const std::string python = py && *py ? py : (::access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3");
  if (!todo.empty()) {
    if (dask) {
      std::vector<std::string> args = {"-m", "varm._dask_bench", "bench-plan", "--scheduler", s.scheduler, "--varm", self, "--"};
      args.insert(args.end(), s.worker_args.begin(), s.worker_args.end());
      children.push_back(spawn(python, args));
      std::string all;
      for (size_t k : todo) all += std::to_string(k) + "\n";
      todo.clear();
      size_t off = 0;  // the driver reads every task before it answers: no deadlock
      while (off < all.size()) {
        const ssize_t n = ::write(children[0].in, all.data() + off, all.size() - off);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;  // it ended early: its message and exit code say why
        off += static_cast<size_t>(n);
      }
      ::close(children[0].in);
      children[0].in = -1;
    } else {
      for (int i = 0; i < s.jobs && !todo.empty(); ++i) children.push_back(spawn(self, s.worker_args));
    }
  }
  auto give = [&](Child& c) {
    while (!dask && !c.task && !todo.empty()) {
      const size_t k = todo.front();
      todo.pop_front();
      c.task = k;
      ++attempts[k];
      if (!send_task(c, k)) return;  // its death is seen by the read side
    }
  };
  for (Child& c : children) give(c);
  std::string failure;
  while (!children.empty()) {
    std::vector<pollfd> fds;
    for (const Child& c : children) fds.push_back({c.out, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("bench-plan: poll: ") + std::strerror(errno));
    }
    for (size_t i = children.size(); i-- > 0;) {
      if (!fds[i].revents) continue;
      Child& c = children[i];
      char chunk[65536];
      const ssize_t n = ::read(c.out, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        c.buffer.append(chunk, static_cast<size_t>(n));
        size_t nl;
        while ((nl = c.buffer.find('\n')) != std::string::npos) {
          const std::string line = c.buffer.substr(0, nl);
          c.buffer.erase(0, nl + 1);
          json j;
          try {
            j = json::parse(line);
          } catch (const json::exception&) {
            j = nullptr;
          }
          if (!j.is_object() || !j["task"].is_number_unsigned() || j["task"].get<size_t>() >= s.tasks) {
            std::cerr << "varm bench-plan: a worker wrote a line that is not a task's record: " << line << "\n";
            continue;
          }
          const size_t k = j["task"].get<size_t>();
          finish(k, std::move(j));
          if (c.task == k) c.task.reset();
        }
        give(c);
        continue;
      }
      // The end of its output: a finished driver, or a worker that died.
      const int status = reap(c);
      const std::optional<size_t> lost = c.task;
      children.erase(children.begin() + static_cast<std::ptrdiff_t>(i));
      if (dask) {
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
          const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
          failure = code == 127 ? "no " + python + " to run the Dask driver (python3 -m varm._dask_bench)"
                                : "the Dask driver (python3 -m varm._dask_bench) ended with exit code " +
                                      std::to_string(code) + " (its message is above)";
        }
        continue;
      }
      if (lost) {
        if (attempts[*lost] >= kMaxAttempts) {
          finish(*lost, {{"status", "error"}, {"success", false}, {"check_passed", false},
                         {"error", "its worker process died " + std::to_string(attempts[*lost]) + " times running it"}});
        } else {
          todo.push_front(*lost);
        }
      }
      if (!todo.empty()) {
        children.push_back(spawn(self, s.worker_args));
        give(children.back());
      }
    }
    // Idle local workers when nothing is left: their input ends, they exit.
    if (!dask && todo.empty())
      for (Child& c : children)
        if (!c.task && c.in >= 0) {
          ::close(c.in);
          c.in = -1;
        }
  }
  if (out_fd > 2) ::close(out_fd);
  size_t missing = 0;
  for (const auto& r : records) missing += !r;
  if (!failure.empty()) {
    // Nothing ran: no file (a fresh one holds only its header).
    if (to_file && fresh && missing == s.tasks) std::filesystem::remove(s.jsonl);
    throw InputError("--scheduler: " + failure + "; " + std::to_string(missing) + " of " + std::to_string(s.tasks) +
                     " runs not done");
  }
  if (missing)
    throw std::runtime_error("bench-plan: " + std::to_string(missing) + " runs were not done (--resume runs them)");
  std::vector<io::BenchRecord> out;
  for (auto& r : records) out.push_back(std::move(*r));
  return out;
}

}  // namespace varm::cli
