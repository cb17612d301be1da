#pragma once
// Bad user input: an exception whose message names the field, what was expected
// and what was found. Programmer errors are asserts, not exceptions.

#include <stdexcept>
#include <string>
#include <vector>

namespace varm {

class InputError : public std::invalid_argument {
 public:
  /// `field` is a path such as "arm.planar.links[2].length" (paper numbering in
  /// messages); `expected` and `found` are short phrases.
  InputError(const std::string& field, const std::string& expected, const std::string& found)
      : std::invalid_argument(field + ": expected " + expected + ", found " + found),
        field_(field) {}
  /// A message that is already complete (e.g. a YAML syntax error).
  explicit InputError(const std::string& message) : std::invalid_argument(message) {}

  /// A complete message about `field`: a reader's error rebuilt with the
  /// document's path or line in it keeps the field it names.
  static InputError about(const std::string& field, const std::string& message) {
    InputError e(message);
    e.field_ = field;
    return e;
  }

  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// Formats a double for messages ("nan", "inf", or shortest round-trip form):
/// for echoing a value the user wrote, exactly as written.
std::string format_number(double value);

/// The one format of computed lengths in summaries, messages and figures: four
/// significant digits, in mm below 1 m and in m from 1 m up ("1.181 mm",
/// "666.8 mm", "3.606 m"; "-inf", "nan" when not finite).
std::string format_length(double metres);
/// Four significant digits and a unit ("2.883 ms", "3192 rad/s").
std::string format_quantity(double value, const char* unit);

/// The name among `valid` nearest to `found` by edit distance, as
/// "; did you mean \"name\"?", or "" when none is near (more edits than
/// max(1, a third of the longer word); case-insensitive).
std::string did_you_mean(const std::string& found, const std::vector<std::string>& valid);

/// Throws InputError(option, "one of <valid>", "\"found\"; did you mean ...")
/// unless `found` is one of `valid`.
void check_choice(const std::string& option, const std::string& found, const std::vector<std::string>& valid);

/// Unless `ok`, throws InputError("<section>.<name>", expected, format_number(found)):
/// the options checks of the planners ("planner.step: expected ..., found -1").
void require(bool ok, const char* section, const char* name, const std::string& expected,
             double found);
/// The common cases of require: a finite number > 0 ("a positive number"), a
/// finite number >= 0 ("a non-negative number"), an integer in [lo, hi].
void require_positive(double value, const char* section, const char* name);
void require_non_negative(double value, const char* section, const char* name);
void require_in_range(int value, int lo, int hi, const char* section, const char* name);

}  // namespace varm
