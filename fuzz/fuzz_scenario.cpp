// libFuzzer target: a scenario file from arbitrary bytes, read as `varm plan`
// and `varm simulate` read it.
//
// Expected outcomes: a valid scenario or an InputError naming the field.
// Anything else (another exception, an assertion, a sanitizer report) is a
// finding and crashes.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "varm/error.hpp"
#include "varm/io/scenario.hpp"
#include "varm/io/yaml_fields.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const varm::io::Scenario s =
        varm::io::read_scenario(varm::io::parse_document(text, "fuzz"), "fuzz.yaml");
    if (s.start.size() != s.arms.dof() || !s.start.allFinite() || !s.goal.allFinite()) std::abort();
  } catch (const varm::InputError&) {
    // Bad input, reported with its field: the expected answer.
  }
  return 0;
}
