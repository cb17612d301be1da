// OutputSet: all outputs or none, existing files unchanged on any failure, the
// mode kept, usage errors (exit 2) apart from file-system failures (exit 3).

#include "varm/io/write/output.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

using io::OutputError;
using io::OutputSet;

void put(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

unsigned mode_of(const std::string& path) {
  struct stat st{};
  EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
  return st.st_mode & 07777;
}

TEST(Output, WritesEveryFileAndKeepsTheModeOfOneItReplaces) {
  const std::string dir = test::temp_dir();
  put(dir + "/old.csv", "old");
  ASSERT_EQ(::chmod((dir + "/old.csv").c_str(), 0600), 0);
  {
    OutputSet out;
    const size_t a = out.add("--csv", dir + "/old.csv");
    const size_t b = out.add("--json", dir + "/new.json");
    out.write(a, "new csv");
    out.write(b, [](std::ostream& o) { o << "{}"; });
    // Nothing is visible before the commit.
    EXPECT_EQ(test::read_text(dir + "/old.csv"), "old");
    EXPECT_FALSE(test::file_exists(dir + "/new.json"));
    out.commit();
  }
  EXPECT_EQ(test::read_text(dir + "/old.csv"), "new csv");
  EXPECT_EQ(test::read_text(dir + "/new.json"), "{}");
  EXPECT_EQ(mode_of(dir + "/old.csv"), 0600u);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(mode_of(dir + "/new.json"), 0666u & ~mask);
  EXPECT_TRUE(test::files_starting_with(dir, ".varm-").empty());
}

TEST(Output, WithoutCommitNothingChangesAndNoTemporaryIsLeft) {
  const std::string dir = test::temp_dir();
  put(dir + "/a.csv", "old a");
  {
    OutputSet out;
    out.write(out.add("--csv", dir + "/a.csv"), "new a");
    out.write(out.add("--svg", dir + "/b.svg"), "new b");
    EXPECT_EQ(test::files_starting_with(dir, ".varm-").size(), 2u);
  }
  EXPECT_EQ(test::read_text(dir + "/a.csv"), "old a");
  EXPECT_FALSE(test::file_exists(dir + "/b.svg"));
  EXPECT_TRUE(test::files_starting_with(dir, ".varm-").empty());
}

// skip(): an output declared but not written after all (a trajectory of a
// plan that did not reach) leaves its file as it was; the others are committed.
TEST(Output, ASkippedOutputIsLeftAsItWas) {
  const std::string dir = test::temp_dir();
  put(dir + "/t.csv", "old trajectory");
  {
    OutputSet out;
    const size_t json = out.add("--json", dir + "/p.json");
    const size_t trajectory = out.add("--trajectory", dir + "/t.csv");
    const size_t fresh = out.add("--html", dir + "/new.html");
    out.write(json, "{}");
    out.write(trajectory, "half written");  // written, then skipped: its temporary goes
    out.skip(trajectory);
    out.skip(fresh);
    out.skip(OutputSet::none);
    EXPECT_EQ(test::files_starting_with(dir, ".varm-").size(), 1u);
    out.commit();
  }
  EXPECT_EQ(test::read_text(dir + "/p.json"), "{}");
  EXPECT_EQ(test::read_text(dir + "/t.csv"), "old trajectory");
  EXPECT_FALSE(test::file_exists(dir + "/new.html"));
  EXPECT_TRUE(test::files_starting_with(dir, ".varm-").empty());
}

TEST(Output, ALongestNameWorks) {
  const std::string dir = test::temp_dir();
  const std::string path = dir + "/" + std::string(250, 'n') + ".json";  // 255 characters, NAME_MAX
  OutputSet out;
  out.write(out.add("--json", path), "x");
  out.commit();
  EXPECT_EQ(test::read_text(path), "x");
}

TEST(Output, ASymbolicLinkKeepsPointingToTheRewrittenFile) {
  const std::string dir = test::temp_dir();
  put(dir + "/real.svg", "old");
  ASSERT_EQ(::symlink((dir + "/real.svg").c_str(), (dir + "/link.svg").c_str()), 0);
  OutputSet out;
  out.write(out.add("--svg", dir + "/link.svg"), "new");
  out.commit();
  struct stat st{};
  ASSERT_EQ(::lstat((dir + "/link.svg").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(test::read_text(dir + "/real.svg"), "new");
}

TEST(Output, ADeviceIsWrittenInPlace) {
  OutputSet out;
  out.write(out.add("--csv", "/dev/null"), "discarded");
  out.commit();
  struct stat st{};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(Output, ARegularFileUnderDevIsReplacedAsAnyFileAndAPipeWrittenInPlace) {
  struct stat st{};
  if (::stat("/dev/shm", &st) != 0 || ::access("/dev/shm", W_OK) != 0) GTEST_SKIP() << "no writable /dev/shm";
  const std::string path = "/dev/shm/varm-output-test-" + std::to_string(::getpid());
  put(path, std::string(4096, 'x'));
  struct stat before{};
  ASSERT_EQ(::stat(path.c_str(), &before), 0);
  {
    OutputSet out;
    out.write(out.add("--json", path), "{}\n");
    out.commit();
  }
  EXPECT_EQ(test::read_text(path), "{}\n");  // not "{}\n" over the old 4096 bytes
  struct stat after{};
  ASSERT_EQ(::stat(path.c_str(), &after), 0);
  EXPECT_NE(after.st_ino, before.st_ino);  // through a temporary, renamed
  ::unlink(path.c_str());
  // A FIFO is written in place (its reader sees the text).
  const std::string dir = test::temp_dir(), fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string seen;
  std::thread reader([&] { seen = test::read_text(fifo); });
  {
    OutputSet out;
    out.write(out.add("--json", fifo), "through the pipe");
    out.commit();
  }
  reader.join();
  EXPECT_EQ(seen, "through the pipe");
}

TEST(Output, UsageErrorsAreInputErrors) {
  const std::string dir = test::temp_dir();
  const std::string in = dir + "/scene.yaml";
  put(in, "scene");
  ASSERT_EQ(::link(in.c_str(), (dir + "/hard.yaml").c_str()), 0);
  ASSERT_EQ(::mkdir((dir + "/sub").c_str(), 0755), 0);
  auto message = [&](const std::vector<std::pair<std::string, std::string>>& adds) {
    try {
      OutputSet out({in});
      for (const auto& [option, path] : adds) out.add(option, path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"--json", in}}).find("other than the input"), std::string::npos);
  EXPECT_NE(message({{"--json", dir + "/hard.yaml"}}).find("other than the input"), std::string::npos);  // inode
  EXPECT_NE(message({{"--json", dir + "/sub/../scene.yaml"}}).find("other than the input"), std::string::npos);
  EXPECT_NE(message({{"--json", dir + "/o.json"}, {"--svg", dir + "/./o.json"}}).find("--json too"),
            std::string::npos);
  EXPECT_NE(message({{"--json", "-"}, {"--csv", "-"}}).find("at most one"), std::string::npos);
  EXPECT_NE(message({{"--json", dir + "/nodir/x.json"}}).find(dir + "/nodir: no such folder"), std::string::npos);
  EXPECT_NE(message({{"--json", dir + "/a/b/x.json"}}).find(dir + "/a/b: no such folder (" + dir + "/a is missing)"),
            std::string::npos);
  EXPECT_NE(message({{"--json", dir + "/sub"}}).find("a directory"), std::string::npos);
  EXPECT_NE(message({{"--json", in + "/x.json"}}).find("not a folder"), std::string::npos);
  EXPECT_EQ(message({{"--json", dir + "/a.json"}, {"--csv", dir + "/a.csv"}, {"--svg", "-"}}), "no error");
  EXPECT_EQ(test::read_text(in), "scene");
}

TEST(Output, AFullDiskLeavesEveryExistingFileAsItWas) {
  test::TmpfsMount disk("64k");
  VARM_SKIP_UNLESS_MOUNTED(disk.ok(), "mounting a tmpfs");
  const std::string a = disk.dir() + "/a.csv", b = disk.dir() + "/b.svg";
  put(a, "old a");
  put(b, "old b");
  try {
    OutputSet out;
    const size_t ia = out.add("--csv", a), ib = out.add("--svg", b);
    out.write(ia, "new a");
    out.write(ib, std::string(1 << 20, 'b'));  // 1 MB into 64 kB
    out.commit();
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(b), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::read_text(a), "old a");
  EXPECT_EQ(test::read_text(b), "old b");
  EXPECT_TRUE(test::files_starting_with(disk.dir(), ".varm-").empty());
}

TEST(Output, AReadOnlyFileSystemAndProcAreOutputErrors) {
  try {
    OutputSet out;
    out.write(out.add("--json", "/proc/version"), "x");
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    // The file exists: the message says that its folder takes no new files.
    EXPECT_NE(std::string(e.what()).find("/proc does not take new files"), std::string::npos) << e.what();
  }
  test::TmpfsMount disk("64k");
  VARM_SKIP_UNLESS_MOUNTED(disk.ok(), "mounting a tmpfs");
  put(disk.dir() + "/a.csv", "old");
  VARM_SKIP_UNLESS_MOUNTED(disk.make_read_only(), "remounting the tmpfs read-only");
  try {
    OutputSet out;
    out.write(out.add("--csv", disk.dir() + "/a.csv"), "new");
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("Read-only file system"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::read_text(disk.dir() + "/a.csv"), "old");
}

}  // namespace
}  // namespace varm
