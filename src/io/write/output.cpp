#include "varm/io/write/output.hpp"

#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <new>
#include <vector>

#include "varm/error.hpp"

namespace varm::io {
namespace {

// ---- Temporaries to remove on a fatal signal -------------------------------
// A plain array that the handler only reads; it is changed with these signals
// blocked, so the handler never sees it half-changed.
const int kFatalSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE};
char** g_temps = nullptr;
size_t g_temps_capacity = 0;
volatile sig_atomic_t g_temps_count = 0;

extern "C" void remove_temporaries_and_die(int sig) {
  // Async-signal-safe: unlink, signal and raise only.
  for (sig_atomic_t i = 0; i < g_temps_count; ++i) ::unlink(g_temps[i]);
  ::signal(sig, SIG_DFL);
  ::raise(sig);  // delivered when the handler returns: the default action
}

class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kFatalSignals) sigaddset(&set, s);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t old_;
};

void install_signal_handlers() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  for (int s : kFatalSignals) {
    struct sigaction old{};
    if (sigaction(s, nullptr, &old) != 0 || old.sa_handler == SIG_IGN) continue;  // keep nohup's choice
    struct sigaction act{};
    act.sa_handler = remove_temporaries_and_die;
    sigemptyset(&act.sa_mask);
    for (int t : kFatalSignals) sigaddset(&act.sa_mask, t);
    sigaction(s, &act, nullptr);
  }
}

// Call with the signals held.
void register_temporary(const std::string& path) {
  if (static_cast<size_t>(g_temps_count) == g_temps_capacity) {
    const size_t cap = g_temps_capacity ? 2 * g_temps_capacity : 16;
    char** grown = static_cast<char**>(std::malloc(cap * sizeof(char*)));
    if (!grown) throw std::bad_alloc();
    for (sig_atomic_t i = 0; i < g_temps_count; ++i) grown[i] = g_temps[i];
    std::free(g_temps);
    g_temps = grown;
    g_temps_capacity = cap;
  }
  char* copy = ::strdup(path.c_str());
  if (!copy) throw std::bad_alloc();
  g_temps[g_temps_count] = copy;
  g_temps_count = g_temps_count + 1;
}

// Call with the signals held.
void unregister_temporary(const std::string& path) {
  for (sig_atomic_t i = 0; i < g_temps_count; ++i)
    if (path == g_temps[i]) {
      std::free(g_temps[i]);
      g_temps[i] = g_temps[g_temps_count - 1];
      g_temps_count = g_temps_count - 1;
      return;
    }
}

// ---- A stream on a file descriptor that remembers its first error ----------
class FdBuffer : public std::streambuf {
 public:
  explicit FdBuffer(int fd) : fd_(fd), buffer_(1 << 16) { reset(); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  void reset() { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  bool drain() {
    if (error_) return false;
    const char* p = pbase();
    size_t left = static_cast<size_t>(pptr() - pbase());
    while (left > 0) {
      const ssize_t w = ::write(fd_, p, left);
      if (w < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      p += w;
      left -= static_cast<size_t>(w);
    }
    reset();
    return true;
  }

  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
};

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// The absolute path with its folder's symbolic links resolved.
std::string normalized(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = fs::absolute(path, ec).lexically_normal();
  if (ec) p = fs::path(path).lexically_normal();
  char buf[PATH_MAX];
  if (::realpath(p.parent_path().c_str(), buf)) return (fs::path(buf) / p.filename()).string();
  return p.string();
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  throw OutputError(path + ": could not be written: " + what + std::strerror(err) +
                    " (no output written; existing files unchanged)");
}

bool write_all(int fd, const char* p, size_t n, int& err) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      err = errno;
      return false;
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

}  // namespace

struct OutputSet::Item {
  std::string option, path;  // as given
  std::string target;        // the file that is replaced (symbolic links resolved)
  std::string name;          // normalized(target), to compare paths
  bool is_stdout = false;
  bool stream = false;       // standard output, a device or a pipe: copied out at commit
  bool exists = false;
  struct stat st{};          // of the existing target
  std::string temp;          // the temporary of a file output
  std::FILE* buffer = nullptr;  // the anonymous temporary of a stream output
  bool written = false;
  bool skipped = false;      // skip(): left as it was
};

OutputSet::OutputSet(const std::vector<std::string>& inputs) {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  new_mode_ = 0666 & ~mask;
  for (const std::string& in : inputs) {
    if (in.empty() || in == "-") continue;
    struct stat st{};
    if (::stat(in.c_str(), &st) == 0) input_ids_.emplace_back(st.st_dev, st.st_ino);
    input_names_.push_back(normalized(in));
    input_paths_.push_back(in);
  }
}

OutputSet::~OutputSet() {
  SignalsHeld held;
  for (Item& it : items_) {
    if (!it.temp.empty()) {
      ::unlink(it.temp.c_str());
      unregister_temporary(it.temp);
    }
    if (it.buffer) std::fclose(it.buffer);
  }
}

size_t OutputSet::add(const std::string& option, const std::string& path) {
  if (path.empty()) return none;
  Item it;
  it.option = option;
  it.path = path;
  if (path == "-") {
    for (const Item& o : items_)
      if (o.is_stdout)
        throw InputError(option, "at most one output on standard output (-)", "- for " + o.option + " too");
    it.is_stdout = it.stream = true;
    items_.push_back(std::move(it));
    return items_.size() - 1;
  }
  it.target = path;
  if (::stat(path.c_str(), &it.st) == 0) {
    it.exists = true;
    if (S_ISDIR(it.st.st_mode)) throw InputError(option, "a file path to write", "\"" + path + "\", a directory");
    // A character device (/dev/null, a terminal) or a pipe (also as /dev/stdout,
    // /dev/fd/N): written in place, at commit. A regular file, wherever it
    // lies (/dev/shm too), is replaced through a temporary as any file.
    it.stream = S_ISCHR(it.st.st_mode) || S_ISFIFO(it.st.st_mode);
    if (!it.stream && !S_ISREG(it.st.st_mode))
      throw InputError(option, "a regular file, a character device or a pipe to write",
                       "\"" + path + "\", " + (S_ISBLK(it.st.st_mode) ? "a block device" : S_ISSOCK(it.st.st_mode) ? "a socket" : "a special file"));
    struct stat lst{};
    char buf[PATH_MAX];
    if (!it.stream && ::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) {
      if (::realpath(path.c_str(), buf))
        it.target = buf;  // write the file the link names, keep the link
      else
        it.stream = true;  // a descriptor's file that no path names (/dev/stdout to a deleted file): in place, truncated
    }
  } else {
    const std::string folder = folder_of(it.target);
    struct stat fst{};
    if (::stat(folder.c_str(), &fst) != 0) {
      if (errno == ENOENT) {
        // Name the first folder on the way that is missing, too.
        std::string missing = folder;
        struct stat ast{};
        for (std::string up = folder_of(missing); up != missing && ::stat(up.c_str(), &ast) != 0; up = folder_of(up))
          missing = up;
        throw InputError(option, "a file in an existing folder",
                         folder + ": no such folder" + (missing == folder ? "" : " (" + missing + " is missing)"));
      }
      if (errno == ENOTDIR) throw InputError(option, "a file in an existing folder", folder + ": not a folder");
    } else if (!S_ISDIR(fst.st_mode)) {
      throw InputError(option, "a file in an existing folder", folder + ": not a folder");
    }
  }
  it.name = normalized(it.target);
  auto same = [&](bool exists, const struct stat& st, const std::string& name, bool other_exists,
                  const struct stat& other_st, const std::string& other_name) {
    if (exists && other_exists) return st.st_dev == other_st.st_dev && st.st_ino == other_st.st_ino;
    return name == other_name;
  };
  for (size_t i = 0; i < input_names_.size(); ++i) {
    bool hit = input_names_[i] == it.name;
    if (it.exists)
      for (const auto& [dev, ino] : input_ids_) hit = hit || (it.st.st_dev == dev && it.st.st_ino == ino);
    if (hit && !it.stream)
      throw InputError(option, "an output path other than the input", "\"" + path + "\", the input file " +
                                                                           input_paths_[i]);
  }
  for (const Item& o : items_)
    if (!o.is_stdout && !(it.stream && o.stream) && same(it.exists, it.st, it.name, o.exists, o.st, o.name))
      throw InputError(option, "a path of its own", "\"" + path + "\", the path of " + o.option + " too");
  items_.push_back(std::move(it));
  return items_.size() - 1;
}

bool OutputSet::any_stdout() const {
  for (const Item& it : items_)
    if (it.is_stdout) return true;
  return false;
}

void OutputSet::write(size_t index, const std::function<void(std::ostream&)>& fill) {
  if (index == none) return;
  Item& it = items_.at(index);
  const std::string& shown = it.is_stdout ? std::string("standard output") : it.path;
  int fd = -1;
  if (it.stream) {
    if (!it.buffer) it.buffer = std::tmpfile();
    if (!it.buffer) fail(shown, "cannot create its temporary file: ", errno);
    fd = ::fileno(it.buffer);
    if (::ftruncate(fd, 0) != 0 || ::lseek(fd, 0, SEEK_SET) != 0) fail(shown, "", errno);
  } else {
    install_signal_handlers();
    const std::string folder = folder_of(it.target);
    std::string tmpl = folder + "/.varm-XXXXXX";
    {
      SignalsHeld held;
      if (!it.temp.empty()) {
        ::unlink(it.temp.c_str());
        unregister_temporary(it.temp);
        it.temp.clear();
      }
      fd = ::mkstemp(tmpl.data());
      if (fd >= 0) {
        it.temp = tmpl;
        register_temporary(tmpl);
      }
    }
    if (fd < 0) {
      const int err = errno;
      if (err == ENOENT)  // the folder exists: its file system takes no new files (/proc)
        fail(shown, "its folder " + folder + " does not take new files: ", err);
      fail(shown, "creating a file in " + folder + " failed: ", err);
    }
    if (it.exists) {
      if (::fchown(fd, it.st.st_uid, it.st.st_gid) != 0) {
        // Not the owner: the new file is ours; the mode is still kept.
      }
    }
    if (::fchmod(fd, it.exists ? (it.st.st_mode & 07777) : new_mode_) != 0) {
      const int err = errno;
      ::close(fd);
      fail(shown, "", err);
    }
  }
  int err = 0;
  try {
    FdBuffer buf(fd);
    std::ostream os(&buf);
    fill(os);
    os.flush();
    err = buf.error();
    if (!err && !os) err = EIO;
  } catch (...) {
    if (!it.stream) ::close(fd);
    throw;
  }
  if (it.stream) {
    if (err) fail(shown, "its temporary file: ", err);
  } else {
    if (!err && ::fsync(fd) != 0 && errno != EINVAL) err = errno;
    if (::close(fd) != 0 && !err) err = errno;
    if (err) fail(shown, "", err);
  }
  it.written = true;
}

void OutputSet::write(size_t index, const std::string& text) {
  write(index, [&text](std::ostream& os) { os.write(text.data(), static_cast<std::streamsize>(text.size())); });
}

void OutputSet::skip(size_t index) {
  if (index == none) return;
  Item& it = items_.at(index);
  SignalsHeld held;
  if (!it.temp.empty()) {
    ::unlink(it.temp.c_str());
    unregister_temporary(it.temp);
    it.temp.clear();
  }
  it.written = false;
  it.skipped = true;
}

void OutputSet::commit() {
  for (const Item& it : items_)
    if (!it.written && !it.skipped) throw std::logic_error("OutputSet::commit: " + it.option + " was declared but not written");
  // Standard output and devices first: if they fail, no file has changed yet.
  std::cout.flush();
  for (Item& it : items_) {
    if (!it.stream || it.skipped) continue;
    const std::string shown = it.is_stdout ? std::string("standard output") : it.path;
    // O_TRUNC: only a regular file reached through a link no path resolves has
    // a length to cut (devices and pipes have none).
    const int out = it.is_stdout ? STDOUT_FILENO
                                 : ::open(it.target.c_str(), O_WRONLY | O_CLOEXEC | (S_ISREG(it.st.st_mode) ? O_TRUNC : 0));
    if (out < 0) fail(shown, "", errno);
    const int in = ::fileno(it.buffer);
    int err = 0;
    if (::lseek(in, 0, SEEK_SET) != 0) err = errno;
    std::vector<char> chunk(1 << 16);
    while (!err) {
      const ssize_t r = ::read(in, chunk.data(), chunk.size());
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) err = errno;
      if (r <= 0) break;
      write_all(out, chunk.data(), static_cast<size_t>(r), err);
    }
    if (!it.is_stdout && ::close(out) != 0 && !err) err = errno;
    if (err) fail(shown, "", err);
  }
  // Then every file at once, with the fatal signals held back until all are renamed.
  SignalsHeld held;
  for (Item& it : items_) {
    if (it.stream || it.skipped) continue;
    if (std::rename(it.temp.c_str(), it.target.c_str()) != 0) fail(it.path, "renaming its temporary failed: ", errno);
    unregister_temporary(it.temp);
    it.temp.clear();
  }
  committed_ = true;
}

}  // namespace varm::io
