#include "varm/io/yaml_fields.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <sys/stat.h>

namespace varm::io {

std::string Field::where() const {
  if (!node.IsDefined()) return "";
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return "";
  return " (line " + std::to_string(mark.line + 1) + ")";
}

std::string Field::describe() const {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Sequence: return "a list of " + std::to_string(node.size());
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar: {
      std::string s = node.Scalar();
      if (s.size() > 40) s = s.substr(0, 40) + "...";
      return "'" + s + "'";
    }
    default: return "nothing";
  }
}

void Field::fail(const std::string& expected, const std::string& found) const {
  throw InputError(path + where(), expected, found);
}

bool Field::has(const std::string& key) const { return node.IsMap() && node[key].IsDefined(); }

Field Field::optional(const std::string& key) const {
  const std::string child = path.empty() ? key : path + "." + key;
  if (!node.IsMap()) return Field{YAML::Node(YAML::NodeType::Undefined), child};
  const YAML::Node& n = node;  // const access does not insert
  return Field{n[key], child};
}

Field Field::required(const std::string& key, const std::string& expected) const {
  if (!node.IsMap()) fail("a mapping with '" + key + "'", describe());
  Field f = optional(key);
  if (!f.node.IsDefined()) throw InputError(f.path + where(), expected, "nothing (the key is missing)");
  return f;
}

Field Field::at(size_t i) const {
  const YAML::Node& n = node;
  return Field{n[i], path + "[" + std::to_string(i + 1) + "]"};
}

void Field::allow_only(std::initializer_list<const char*> allowed) const {
  if (!node.IsMap()) fail("a mapping", describe());
  std::vector<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    // yaml-cpp keeps the first of repeated keys silently; a repeat is a mistake.
    for (const std::string& s : seen)
      if (s == key) {
        Field k{kv.first, path.empty() ? key : path + "." + key};
        throw InputError(k.path + k.where(), "each key once", "the key '" + key + "' repeated");
      }
    seen.push_back(key);
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      Field k{kv.first, path.empty() ? key : path + "." + key};
      throw InputError(k.path + k.where(), "one of the keys " + list, "an unknown key '" + key + "'");
    }
  }
}

double Field::as_double() const {
  if (!node.IsScalar()) fail("a number", describe());
  const std::string& s = node.Scalar();
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  const bool parsed = !s.empty() && end && *end == '\0';
  if (!parsed) {
    // YAML spellings of special values.
    if (s == ".nan" || s == ".NaN" || s == ".NAN") fail("a finite number", "nan");
    if (s == ".inf" || s == ".Inf" || s == "+.inf" || s == "-.inf" || s == "-.Inf")
      fail("a finite number", s);
    fail("a number", describe());
  }
  if (errno == ERANGE && std::isinf(v)) fail("a number that fits a double", describe());
  if (!std::isfinite(v)) fail("a finite number", describe());
  return v;
}

double Field::as_positive() const {
  const double v = as_double();
  if (!(v > 0)) fail("a positive number", format_number(v));
  return v;
}

double Field::as_non_negative() const {
  const double v = as_double();
  if (v < 0) fail("a non-negative number", format_number(v));
  return v;
}

int Field::as_int() const {
  const double v = as_double();
  if (v != std::floor(v) || std::abs(v) > 1e9) fail("an integer", describe());
  return static_cast<int>(v);
}

bool Field::as_bool() const {
  if (!node.IsScalar()) fail("true or false", describe());
  const std::string& s = node.Scalar();
  if (s == "true" || s == "True" || s == "yes") return true;
  if (s == "false" || s == "False" || s == "no") return false;
  fail("true or false", describe());
}

std::string Field::as_string() const {
  if (!node.IsScalar()) fail("a string", describe());
  return node.Scalar();
}

size_t Field::sequence_size(size_t min_size) const {
  if (!node.IsSequence()) fail("a list", describe());
  if (node.size() < min_size)
    fail("a list of at least " + std::to_string(min_size), "a list of " + std::to_string(node.size()));
  return node.size();
}

Eigen::VectorXd Field::as_vector(int size) const {
  if (!node.IsSequence())
    fail(size >= 0 ? "a list of " + std::to_string(size) + " numbers" : "a list of numbers",
         describe());
  const int n = static_cast<int>(node.size());
  if (size >= 0 && n != size)
    fail("a list of " + std::to_string(size) + " numbers", "a list of " + std::to_string(n));
  if (size < 0 && n == 0) fail("a non-empty list of numbers", "an empty list");
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = at(static_cast<size_t>(i)).as_double();
  return v;
}

Field parse_document(const std::string& text, const std::string& source) {
  if (text.find('\0') != std::string::npos)
    throw InputError(source + ": expected a YAML or JSON text, found binary data (a NUL byte)");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source + " (line " + std::to_string(e.mark.line + 1) + ", column " +
                     std::to_string(e.mark.column + 1) + "): expected valid YAML or JSON, found a syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": expected valid YAML or JSON, found an error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull())
    throw InputError(source + ": expected a mapping, found an empty document");
  if (!root.IsMap())
    throw InputError(source + ": expected a mapping at the top level, found " +
                     Field{root, ""}.describe());
  return Field{root, ""};
}

Field load_document(const std::string& path) {
  std::string text;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    return parse_document(text, "stdin");
  }
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": expected a readable file, found no such file");
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": expected a file, found a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": expected a readable file, found one that cannot be opened");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_document(ss.str(), path);
}

}  // namespace varm::io
