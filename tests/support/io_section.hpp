#pragma once
// Reading one section of a YAML text in io tests, and the message of the
// InputError it raises.

#include <string>

#include "varm/error.hpp"
#include "varm/io/read/yaml_fields.hpp"

namespace varm::test {

/// read(the field `key` of the document `text`).
template <class Read>
auto read_section(const std::string& text, const char* key, Read read) {
  return read(io::parse_document(text, "test").required(key, key));
}

/// The message of the InputError that f() throws, or "no error".
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace varm::test
