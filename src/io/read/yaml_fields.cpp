#include "varm/io/read/yaml_fields.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <sys/stat.h>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "varm/input_limits.hpp"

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
  const YAML::Node c = n[key];
  // A missing key: an undefined node that can still be asked (a const
  // lookup's own result throws InvalidNode on IsMap() and the like).
  if (!c.IsDefined()) return Field{YAML::Node(YAML::NodeType::Undefined), child};
  return Field{c, child};
}

Field Field::required(const std::string& key, const std::string& expected) const {
  if (!node.IsMap()) fail("a mapping with '" + key + "'", describe());
  Field f = optional(key);
  if (!f.node.IsDefined()) throw InputError(f.path + where(), expected, "nothing (the key is missing)");
  return f;
}

Field Field::at(size_t i) const {
  const YAML::Node& n = node;
  const std::string child = path + "[" + std::to_string(i + 1) + "]";
  if (!n.IsDefined() || !n.IsSequence()) return Field{YAML::Node(YAML::NodeType::Undefined), child};
  const YAML::Node c = n[i];
  if (!c.IsDefined()) return Field{YAML::Node(YAML::NodeType::Undefined), child};
  return Field{c, child};
}

void Field::allow_only(std::initializer_list<const char*> allowed) const {
  allow_only(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void Field::allow_only(const std::vector<std::string>& allowed) const {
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
    for (const std::string& a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Field k{kv.first, path.empty() ? key : path + "." + key};
      throw InputError(k.path + k.where(), "one of the keys " + list,
                       "an unknown key '" + key + "'" + did_you_mean(key, allowed));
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

std::string Field::as_choice(const std::vector<std::string>& valid, const std::string& expected) const {
  if (!node.IsScalar()) fail(expected, describe());
  const std::string& v = node.Scalar();
  for (const std::string& c : valid)
    if (v == c) return v;
  std::string shown = v.size() > 40 ? v.substr(0, 40) + "..." : v;
  fail(expected, "'" + shown + "'" + did_you_mean(v, valid));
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

namespace {

// What a document may hold, checked on the parser's events before any node is
// built (kMaxNodes, kMaxNesting, kMaxObstacles, kMaxObstacleVertices,
// kMaxTotalVertices): the first event past a limit stops the parse, so neither
// time nor memory grows with what lies beyond it. The events come in document
// order, each container's before its content, so the depth is checked before
// yaml-cpp's recursive parser descends any further.
class LimitsCheck : public YAML::EventHandler {
 public:
  explicit LimitsCheck(const std::string& source) : source_(source) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { leaf(mark, ""); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { leaf(mark, ""); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    // As read (escapes decoded): every string of the document is UTF-8.
    if (invalid_utf8_at(value) != std::string::npos) {
      const bool key = !stack_.empty() && stack_.back().map && stack_.back().items % 2 == 0;
      const std::string& field = stack_.empty() || key ? std::string() : stack_.back().key;
      refuse(mark, field, key ? "keys in UTF-8" : "text in UTF-8",
             "'" + printable_utf8(value.size() > 60 ? value.substr(0, 60) : value) + "' (byte " +
                 std::to_string(invalid_utf8_at(value) + 1) + " is not UTF-8)");
    }
    leaf(mark, value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, true);
  }
  void OnMapEnd() override { close(); }

 private:
  enum class Role { Other, Obstacles, Obstacle, Vertices };
  struct Frame {
    bool map;
    Role role;
    size_t items = 0;        // elements of a list, or keys + values of a mapping
    std::string key;         // a mapping's current key
  };

  [[noreturn]] void refuse(const YAML::Mark& mark, const std::string& what, const std::string& expected,
                           const std::string& found) const {
    throw InputError(source_ + (what.empty() ? "" : ": " + what) + " (line " + std::to_string(mark.line + 1) +
                         ", column " + std::to_string(mark.column + 1) + ")",
                     expected, found);
  }

  // Counts a node; returns the role it would have as a container.
  Role count(const YAML::Mark& mark) {
    if (++nodes_ > kMaxNodes)
      refuse(mark, "", "at most " + std::to_string(kMaxNodes) + " numbers, strings, lists and mappings",
             "more (the document is too large)");
    if (stack_.empty()) return Role::Other;
    Frame& f = stack_.back();
    const size_t index = f.items++;
    if (f.map) {
      const bool is_value = index % 2 == 1;
      if (!is_value) return Role::Other;
      if (stack_.size() == 1 && f.key == "obstacles") return Role::Obstacles;
      if (f.role == Role::Obstacle && (f.key == "polygon" || f.key == "polyline")) return Role::Vertices;
      return Role::Other;
    }
    if (f.role == Role::Obstacles) {
      if (index >= kMaxObstacles)
        refuse(mark, "obstacles", "at most " + std::to_string(kMaxObstacles) + " obstacles",
               "more (obstacle " + std::to_string(index + 1) + " here)");
      return Role::Obstacle;
    }
    if (f.role == Role::Vertices) {
      if (index >= kMaxObstacleVertices)
        refuse(mark, "obstacles", "at most " + std::to_string(kMaxObstacleVertices) + " vertices per polygon or polyline",
               "more (vertex " + std::to_string(index + 1) + " here)");
      if (++vertices_ > kMaxTotalVertices)
        refuse(mark, "obstacles", "at most " + std::to_string(kMaxTotalVertices) + " vertices in all obstacles",
               "more");
    }
    return Role::Other;
  }

  void leaf(const YAML::Mark& mark, const std::string& value) {
    const bool key = !stack_.empty() && stack_.back().map && stack_.back().items % 2 == 0;
    count(mark);
    if (key) stack_.back().key = value;
  }

  void open(const YAML::Mark& mark, bool map) {
    const bool key = !stack_.empty() && stack_.back().map && stack_.back().items % 2 == 0;
    const Role role = count(mark);
    if (key) stack_.back().key.clear();
    if (static_cast<int>(stack_.size()) >= kMaxNesting)
      refuse(mark, "", "at most " + std::to_string(kMaxNesting) + " levels of nested lists and mappings",
             "nested too deeply (level " + std::to_string(stack_.size() + 1) + " here)");
    stack_.push_back({map, map && role != Role::Obstacle ? Role::Other : role, 0, {}});
  }

  void close() {
    if (!stack_.empty()) stack_.pop_back();
  }

  const std::string& source_;
  std::vector<Frame> stack_;
  size_t nodes_ = 0, vertices_ = 0;
};

// The deepest nesting of flow collections ([ and {) in the text, refused past
// kMaxNesting before yaml-cpp sees it: its scanner reads every bracket of a
// line of them ahead of its parser (5 million took 69 s and 1.4 GB before the
// parser's first event). Quoted scalars and comments are skipped; block
// nesting is left to LimitsCheck, which the parser reaches in time.
void check_flow_nesting(const std::string& text, const std::string& source) {
  int depth = 0, line = 1;
  size_t line_start = 0;
  auto starts_token = [&](size_t i) {
    if (i == 0 || i == line_start) return true;
    const char p = text[i - 1];
    return p == ' ' || p == '\t' || p == '[' || p == '{' || p == ',' || p == ':' || p == '-' || p == '?';
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = i + 1;
    } else if (c == '#' && (i == line_start || text[i - 1] == ' ' || text[i - 1] == '\t')) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if ((c == '"' || c == '\'') && starts_token(i)) {
      for (++i; i < text.size(); ++i) {
        if (text[i] == '\n') {
          ++line;
          line_start = i + 1;
        } else if (c == '"' && text[i] == '\\') {
          ++i;
        } else if (text[i] == c) {
          if (c == '\'' && i + 1 < text.size() && text[i + 1] == '\'') ++i;  // '' inside '...'
          else break;
        }
      }
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting)
        throw InputError(source + " (line " + std::to_string(line) + ", column " + std::to_string(i - line_start + 1) +
                             ")",
                         "at most " + std::to_string(kMaxNesting) + " levels of nested lists and mappings",
                         "nested too deeply (level " + std::to_string(depth) + " here)");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

[[noreturn]] void syntax_error(const std::string& source, const YAML::Mark& mark, const std::string& found) {
  throw InputError(source + " (line " + std::to_string(mark.line + 1) + ", column " + std::to_string(mark.column + 1) +
                   "): expected valid YAML or JSON, found " + found);
}

}  // namespace

Field parse_document(const std::string& text, const std::string& source) {
  if (text.size() > kMaxInputBytes)
    throw InputError(source, "at most " + std::to_string(kMaxInputBytes >> 20) + " MiB of text",
                     std::to_string(text.size()) + " bytes");
  if (text.find('\0') != std::string::npos)
    throw InputError(source + ": expected a YAML or JSON text, found binary data (a NUL byte)");
  check_flow_nesting(text, source);
  YAML::Node root;
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      LimitsCheck limits(source);
      parser.HandleNextDocument(limits);
    }
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own guard (LimitsCheck stops first; kept in case it does not).
    syntax_error(source, e.mark, "lists and mappings nested too deeply");
  } catch (const YAML::ParserException& e) {
    syntax_error(source, e.mark, "a syntax error: " + e.msg);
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

namespace {

// Reads at most kMaxInputBytes + 1 bytes, so that a larger input is refused
// without being held in memory.
std::string read_bounded(std::istream& in) {
  std::string text;
  char buf[1 << 16];
  while (in && text.size() <= kMaxInputBytes) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<size_t>(in.gcount()));
  }
  return text;
}

[[noreturn]] void too_large(const std::string& source, const std::string& found) {
  throw InputError(source, "at most " + std::to_string(kMaxInputBytes >> 20) + " MiB (" +
                               std::to_string(kMaxInputBytes) + " bytes) of text", found);
}

}  // namespace

std::size_t invalid_utf8_at(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = p[i];
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (c < 0x80) len = 1;
    else if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c >= 0xE0 && c <= 0xEF) len = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
    else if (c >= 0xF0 && c <= 0xF4) len = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
    else return i;
    if (i + len > n) return i;
    for (std::size_t k = 1; k < len; ++k) {
      const unsigned b = p[i + k];
      if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xBF)) return i;
    }
    i += len;
  }
  return std::string::npos;
}

std::string printable_utf8(const std::string& s) {
  std::string out;
  std::size_t i = 0;
  while (i < s.size()) {
    const std::string rest = s.substr(i);
    const std::size_t bad = invalid_utf8_at(rest);
    if (bad == std::string::npos) {
      out += rest;
      break;
    }
    out += rest.substr(0, bad);
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned char>(rest[bad]));
    out += hex;
    i += bad + 1;
  }
  return out;
}

void require_utf8(const std::string& s, const std::string& field, const std::string& what) {
  const std::size_t bad = invalid_utf8_at(s);
  if (bad == std::string::npos) return;
  throw InputError(field, what + " in UTF-8",
                   "'" + printable_utf8(s) + "' (byte " + std::to_string(bad + 1) + " is not UTF-8)");
}

std::string path_error_text(int err) {
  switch (err) {
    case ENOENT: return "no such file";
    case ELOOP: return "a symbolic link loop";
    case ENOTDIR: return "a path through a file that is not a folder";
    case EACCES: return "permission denied";
    case ENAMETOOLONG: return "a name too long";
    default: return std::strerror(err);
  }
}

Field load_document(const std::string& path) {
  if (path == "-") {
    const std::string text = read_bounded(std::cin);
    if (text.size() > kMaxInputBytes) too_large("stdin", "more");
    return parse_document(text, "stdin");
  }
  require_utf8(path, "the file name", "a file name");  // the scenario's name may come from it
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(path + ": expected a readable file, found " + path_error_text(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": expected a file, found a directory");
  if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > kMaxInputBytes)
    too_large(path, std::to_string(st.st_size) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": expected a readable file, found one that cannot be opened");
  const std::string text = read_bounded(in);
  if (text.size() > kMaxInputBytes) too_large(path, "more");
  return parse_document(text, path);
}

}  // namespace varm::io
