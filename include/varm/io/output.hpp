#pragma once
// Writing result files whole or not at all.

#include <string>

namespace varm::io {

/// Writes `content` to `path` through a temporary file in the same folder and a
/// rename, so that no partial file is ever left. Throws InputError naming the
/// path when it cannot be written (missing folder, no permission, a directory).
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace varm::io
