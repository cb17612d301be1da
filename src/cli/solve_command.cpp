#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "varm/io/write/output.hpp"
#include "varm/io/run/plan_run.hpp"
#include "varm/io/run/solve_request.hpp"

namespace varm::cli {

Command add_solve_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "solve", "One step of the virtual-arm inverse kinematics (eq. 11-14); prints JSON");
  cmd->add_option("REQUEST", *path, "Request file (YAML or JSON), or - for standard input")
      ->required();
  return {cmd, [path] {
            const io::SolveRequest request = io::read_solve_request(io::load_document(*path), *path);
            std::cout << io::run_solve(request);
            flush_stdout();
            return 0;
          }};
}

void add_output_options(CLI::App* app, OutputPaths& paths, bool html) {
  app->add_option("--json", paths.json,
                  "Write the JSON result here (- for standard output, where it goes without --json unless "
                  "another output is -)");
  app->add_option("--csv", paths.csv, "Write the CSV trajectory here (- for standard output)");
  app->add_option("--svg", paths.svg, "Write an SVG picture here (- for standard output)");
  if (html) app->add_option("--html", paths.html, "Write a self-contained HTML animation here (- for standard output)");
  app->footer("Outputs are written all or none, and never over the input file; at most one is - (standard output). "
              "Exit codes: 0 success, 1 ran without success, 2 invalid input or usage, 3 an output could not be "
              "written.");
}

void flush_stdout() {
  errno = 0;
  std::cout.flush();
  int err = errno;
  const bool failed = !std::cout;
  if (std::fflush(stdout) != 0 && !err) err = errno;
  if (failed || std::ferror(stdout)) {
    std::cout.clear();
    std::clearerr(stdout);
    throw io::OutputError(std::string("standard output: could not be written") +
                          (err ? std::string(": ") + std::strerror(err) : std::string()));
  }
}

CLI::Validator positive_seconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        const bool number = !text.empty() && end && *end == '\0';
        if (!number || !(v > 0) || !std::isfinite(v))
          return "expected a positive finite number of seconds, found " + (text.empty() ? std::string("nothing") : text);
        return std::string();
      },
      "POSITIVE");
}

}  // namespace varm::cli
