// libFuzzer target: a `varm solve` request from arbitrary bytes.
//
// Expected outcomes: a valid request whose step is computed, or an InputError
// naming the field. Anything else (another exception, an assertion, a sanitizer
// report, a non-finite step from a valid request) is a finding and crashes.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "varm/error.hpp"
#include "varm/io/run/solve_request.hpp"
#include "varm/io/read/yaml_fields.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const varm::io::SolveRequest request =
        varm::io::read_solve_request(varm::io::parse_document(text, "fuzz"));
    // The step costs O(rows cols min(rows, cols)); keep each input fast so the
    // fuzzer explores instead of timing out on a 10000-link arm.
    if (request.arms.rows() * request.arms.dof() > 4096) return 0;
    const std::string out = varm::io::run_solve(request);
    // run_solve throws std::runtime_error (uncaught here) on a non-finite step;
    // nlohmann::json would print one as null.
    if (out.empty() || out.find("null") != std::string::npos) std::abort();
  } catch (const varm::InputError&) {
    // Bad input, reported with its field: the expected answer.
  }
  return 0;
}
