#pragma once
// Writing a command's outputs all or nothing: every output goes to a temporary
// file in its target folder; only when every one was written, synced and closed
// are they renamed onto their targets. A failure (or SIGINT, SIGTERM, SIGHUP,
// SIGPIPE) removes the temporaries and leaves every existing file as it was.

#include <cstddef>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace varm::io {

/// An output that could not be written although its path is valid (full disk,
/// read-only file system, permissions): exit code 3.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputSet {
 public:
  static constexpr size_t none = static_cast<size_t>(-1);

  /// `inputs`: files no output may be (the scenario); "" and "-" are skipped.
  explicit OutputSet(const std::vector<std::string>& inputs = {});
  /// Removes the temporaries unless commit() succeeded.
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Declares the output of `option` (e.g. "--json") at `path`: "" declares
  /// nothing (returns `none`), "-" is standard output. Throws InputError (a
  /// usage error) when the path is a folder, its folder does not exist, it is
  /// an input or another output (same device and inode when both exist, the
  /// same normalized path otherwise), or a second output is "-".
  size_t add(const std::string& option, const std::string& path);
  /// Whether an output is standard output.
  bool any_stdout() const;

  /// Streams output `index` into its temporary file through `fill`; `none`
  /// does nothing. Throws OutputError when it cannot be written.
  void write(size_t index, const std::function<void(std::ostream&)>& fill);
  void write(size_t index, const std::string& text);
  /// Output `index` is not written after all (a trajectory of a plan that did
  /// not reach): its temporary, if any, removed; commit leaves its target as it was.
  void skip(size_t index);

  /// Copies the outputs for standard output (and devices, pipes) out, then
  /// renames every temporary onto its target with SIGINT/SIGTERM held back, so
  /// that a signal finds either all old or all new files. Throws OutputError.
  void commit();

 private:
  struct Item;
  std::vector<Item> items_;
  std::vector<std::pair<unsigned long, unsigned long>> input_ids_;  // device, inode
  std::vector<std::string> input_names_, input_paths_;
  unsigned new_mode_ = 0644;
  bool committed_ = false;
};

}  // namespace varm::io
