#include "varm/io/read/options_io.hpp"

namespace varm::io {

void rethrow_as_written(const Field& block, const std::string& section, const InputError& e) {
  const std::string& field = e.field();
  const std::string prefix = section + ".";
  if (field.compare(0, prefix.size(), prefix) != 0) throw e;
  // "<section>.a.b": the key b of the block a of `block`, when the file gives it.
  Field f = block;
  std::string rest = field.substr(prefix.size());
  while (!rest.empty()) {
    const size_t dot = rest.find('.');
    const std::string key = rest.substr(0, dot);
    if (!f.is_map() || !f.has(key)) throw e;
    f = f.optional(key);
    rest = dot == std::string::npos ? "" : rest.substr(dot + 1);
  }
  const std::string what = e.what();
  throw InputError::about(f.path + f.where(), f.path + f.where() + what.substr(field.size()));
}

}  // namespace varm::io
