#pragma once
// The scenario's `controller:` block: ReactiveOptions by their names
// (planning/reactive_controller.hpp; keys in docs/FORMAT.md).

#include "varm/io/read/yaml_fields.hpp"
#include "varm/planning/reactive_controller.hpp"

namespace varm::io {

/// `controller:` (undefined or null: the defaults). Unknown keys and
/// out-of-range values are InputErrors naming "controller.<key> (line N)".
ReactiveOptions read_controller_options(const Field& controller);

}  // namespace varm::io
