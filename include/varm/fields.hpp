#pragma once
// Options declared once. Each options struct that users set by name (a
// scenario's block, a request, a Python attribute) lists its fields in one
// member, as Drake's Serialize(Archive*):
//
//   template <class Visitor> void visit_fields(Visitor& v) {
//     v("search_radius", search_radius);  // a number, integer or boolean
//     v("decomposition", decomposition, kRankDecompositionNames);  // an enum by its names
//     v("solver", solver);                // a nested options struct
//   }
//
// in the order the files, the JSON and the docs give them. That list drives
// the YAML reader (io/read/options_io.hpp), the JSON writers, the Python
// attributes and the check that docs/FORMAT.md names every key. Ranges are
// not part of it: they live in the struct's validate().

#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace varm {

/// One value of an enum and the name files and outputs spell it by.
template <class E>
struct EnumName {
  E value;
  const char* name;
};

/// The name of `value` in `names` ("unknown" when it has none).
template <class E, std::size_t N>
const char* name_of(E value, const EnumName<E> (&names)[N]) {
  for (const EnumName<E>& n : names)
    if (n.value == value) return n.name;
  return "unknown";
}

/// Whether T lists its fields (has a visit_fields member template).
template <class T, class = void>
struct has_fields : std::false_type {};
template <class T>
struct has_fields<T, std::void_t<decltype(std::declval<T&>().visit_fields(std::declval<int&>()))>> : std::true_type {};

namespace detail {
struct FieldNames {
  std::vector<std::string> names;
  template <class T>
  void operator()(const char* name, T&) { names.emplace_back(name); }
  template <class E, std::size_t N>
  void operator()(const char* name, E&, const EnumName<E> (&)[N]) { names.emplace_back(name); }
};
}  // namespace detail

/// The keys of O's fields, in their order.
template <class O>
std::vector<std::string> field_names() {
  O o;
  detail::FieldNames v;
  o.visit_fields(v);
  return v.names;
}

}  // namespace varm
