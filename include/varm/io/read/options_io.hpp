#pragma once
// Options structs read from YAML and written to JSON by their one field list
// (visit_fields, varm/fields.hpp): the keys a block accepts, how each is
// read, the JSON object of the values. Ranges are the struct's validate();
// check_as_written reports its errors where the file wrote the value.

#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "varm/error.hpp"
#include "varm/fields.hpp"
#include "varm/io/read/yaml_fields.hpp"

namespace varm::io {

namespace detail {

/// "a, b or c".
template <class E, std::size_t N>
std::string choices_text(const EnumName<E> (&names)[N]) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i) s += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(names[i].name);
  return s;
}

struct FieldReader;
struct JsonWriter;

}  // namespace detail

/// Reads the keys `block` gives into `o` (absent ones keep their values):
/// unknown keys are InputErrors with "did you mean" (Field::allow_only),
/// each value is read by its type (a finite number, an integer, a boolean,
/// an enum's name, a nested block). No ranges: call validate() after,
/// through check_as_written. `other_keys`: keys the block may hold beside
/// O's fields, read by the caller.
template <class O>
void read_fields(const Field& block, O& o, const std::vector<std::string>& other_keys = {});

/// O's fields as a JSON object, in nlohmann's key order; enums by their
/// names, nested options structs as objects.
template <class O>
nlohmann::json fields_json(const O& o);

/// Runs `check` (a validate() naming its fields "<section>.<key>", nested
/// ones "<section>.<key>.<key>"); an InputError about a key that `block`
/// gives is thrown again naming it as the file wrote it, with its line:
/// "planner.k_i (line 7): expected a number > 1, found 0.5".
[[noreturn]] void rethrow_as_written(const Field& block, const std::string& section, const InputError& e);
template <class Check>
void check_as_written(const Field& block, const std::string& section, Check&& check) {
  try {
    check();
  } catch (const InputError& e) {
    rethrow_as_written(block, section, e);
  }
}
namespace detail {

struct FieldReader {
  const Field& block;
  void operator()(const char* name, double& x) const {
    if (block.has(name)) x = block.optional(name).as_double();
  }
  void operator()(const char* name, int& x) const {
    if (block.has(name)) x = block.optional(name).as_int();
  }
  void operator()(const char* name, bool& x) const {
    if (block.has(name)) x = block.optional(name).as_bool();
  }
  template <class E, std::size_t N>
  void operator()(const char* name, E& x, const EnumName<E> (&names)[N]) const {
    if (!block.has(name)) return;
    std::vector<std::string> valid;
    for (const EnumName<E>& n : names) valid.emplace_back(n.name);
    const std::string v = block.optional(name).as_choice(valid, choices_text(names));
    for (const EnumName<E>& n : names)
      if (v == n.name) x = n.value;
  }
  template <class T, class = std::enable_if_t<has_fields<T>::value>>
  void operator()(const char* name, T& x) const {
    if (block.has(name)) read_fields(block.optional(name), x);
  }
};

struct JsonWriter {
  nlohmann::json& out;
  template <class T>
  void operator()(const char* name, T& x) const {
    if constexpr (has_fields<T>::value) out[name] = fields_json(x);
    else out[name] = x;
  }
  template <class E, std::size_t N>
  void operator()(const char* name, E& x, const EnumName<E> (&names)[N]) const {
    out[name] = name_of(x, names);
  }
};

}  // namespace detail

template <class O>
void read_fields(const Field& block, O& o, const std::vector<std::string>& other_keys) {
  std::vector<std::string> keys = field_names<O>();
  keys.insert(keys.end(), other_keys.begin(), other_keys.end());
  block.allow_only(keys);
  detail::FieldReader r{block};
  o.visit_fields(r);
}

template <class O>
nlohmann::json fields_json(const O& o) {
  O copy = o;  // visit_fields is one list for reading and writing, so not const
  nlohmann::json out = nlohmann::json::object();
  detail::JsonWriter w{out};
  copy.visit_fields(w);
  return out;
}

}  // namespace varm::io
