#pragma once
// Runs the varm executable and captures its exit code, stdout and stderr.

#include <string>
#include <vector>

namespace varm::test {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

/// Runs `varm ARGS...` with `stdin_text` on standard input.
CliRun run_varm(const std::vector<std::string>& args, const std::string& stdin_text = "");
/// Writes `text` to a fresh temporary file and returns its path.
std::string temp_file(const std::string& text, const std::string& suffix = ".yaml");
/// A fresh empty temporary directory.
std::string temp_dir();
std::string read_text(const std::string& path);
bool file_exists(const std::string& path);

}  // namespace varm::test
