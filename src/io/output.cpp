#include "varm/io/output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "varm/error.hpp"

namespace varm::io {

void write_file_atomically(const std::string& path, const std::string& content) {
  struct stat st{};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw InputError(path + ": expected a file path to write, found a directory");
  std::string tmpl = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0)
    throw InputError(path + ": expected a writable path, found: " + std::strerror(errno));
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t w = ::write(fd, content.data() + done, content.size() - done);
    if (w < 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(tmpl.c_str());
      throw InputError(path + ": writing failed: " + std::strerror(err));
    }
    done += static_cast<size_t>(w);
  }
  ::fchmod(fd, 0644);
  if (::close(fd) != 0 || std::rename(tmpl.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    throw InputError(path + ": writing failed: " + std::strerror(err));
  }
}

}  // namespace varm::io
