#pragma once
// Reading YAML nodes into validated values, with errors that name the field
// (a path such as "arm.planar.links[2].length"), what was expected, what was
// found and the line in the file. List positions count from 1.

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "varm/error.hpp"

namespace varm::io {

/// Where a field stood in its document, kept after the document is gone (a
/// check made after loading names it as Field::fail would).
struct FieldPlace {
  std::string name;  ///< the path and " (line N)": "start (line 7)"; without a line, the path
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw InputError(name, expected, found);
  }
};

/// A node and its path in the document.
struct Field {
  YAML::Node node;
  std::string path;

  /// The child `key`; throws "path.key: expected ..., found nothing" when absent.
  Field required(const std::string& key, const std::string& expected) const;
  /// The child `key`, or an undefined node when absent.
  Field optional(const std::string& key) const;
  bool has(const std::string& key) const;
  /// The i-th element of a sequence (0-based here, 1-based in the path).
  Field at(size_t i) const;

  /// Throws naming the first key that is not in `allowed`.
  void allow_only(std::initializer_list<const char*> allowed) const;
  void allow_only(const std::vector<std::string>& allowed) const;

  [[noreturn]] void fail(const std::string& expected, const std::string& found) const;
  std::string where() const;  ///< " (line N)" or ""
  FieldPlace place() const { return {path + where()}; }
  std::string describe() const;  ///< what the node holds, for "found ..."

  bool is_map() const { return node.IsMap(); }
  bool is_sequence() const { return node.IsSequence(); }
  bool is_scalar() const { return node.IsScalar(); }

  double as_double() const;                  ///< a finite number
  double as_positive() const;                ///< > 0
  double as_non_negative() const;            ///< >= 0
  int as_int() const;                        ///< an integer
  bool as_bool() const;
  std::string as_string() const;
  /// A string among `valid`; otherwise fails with `expected` and, when one is
  /// near, "did you mean ..." (varm::did_you_mean).
  std::string as_choice(const std::vector<std::string>& valid, const std::string& expected) const;
  /// A sequence of finite numbers; `size` < 0 means any length (at least one).
  Eigen::VectorXd as_vector(int size = -1) const;
  size_t sequence_size(size_t min_size = 0) const;  ///< a sequence of at least min_size
};

/// Every string that can reach an output (JSON, HTML) is UTF-8, checked when
/// it is read: the scalars of a document (parse_document), file names
/// (load_document, and the URDF and mesh files a document names) and URDF
/// files' text. The offset of the first byte of `s` that is not part of valid
/// UTF-8 (overlong forms and surrogates included), or std::string::npos.
std::size_t invalid_utf8_at(const std::string& s);
/// `s` for a message: each byte that is not valid UTF-8 shown as \xHH.
std::string printable_utf8(const std::string& s);
/// Throws InputError(field, "<what> in UTF-8", "'<s as printable_utf8>' (byte N is not UTF-8)")
/// unless `s` is valid UTF-8.
void require_utf8(const std::string& s, const std::string& field, const std::string& what);

/// Why a path could not be opened or stat()ed, from errno: "no such file"
/// (ENOENT), "a symbolic link loop" (ELOOP), "a path through a file that is not
/// a folder" (ENOTDIR), "permission denied" (EACCES), else strerror's text.
std::string path_error_text(int err);

/// Parses a document from text; a syntax error names `source` and the line.
/// The limits of varm/input_limits.hpp (size, nesting, nodes, obstacles and
/// their vertices) are checked while parsing, before the document is built.
Field parse_document(const std::string& text, const std::string& source);
/// Reads a file (or "-" for stdin) and parses it; missing or unreadable files,
/// directories, empty documents and inputs over kMaxInputBytes (checked on
/// the file's size before reading, and while reading) are InputErrors.
Field load_document(const std::string& path);

}  // namespace varm::io
