#include "varm/io/read/controller_io.hpp"

#include "varm/io/read/options_io.hpp"

namespace varm::io {

ReactiveOptions read_controller_options(const Field& c) {
  ReactiveOptions o;
  if (!c.node.IsDefined() || c.node.IsNull()) return o;
  read_fields(c, o);
  check_as_written(c, "controller", [&] { validate(o); });
  return o;
}

}  // namespace varm::io
