#include "varm/io/read/solver_io.hpp"

#include "varm/io/read/options_io.hpp"

namespace varm::io {

SolverOptions read_solver_options(const Field& s) {
  SolverOptions o;
  read_fields(s, o);
  check_as_written(s, "solver", [&] { validate(o); });
  return o;
}

}  // namespace varm::io
