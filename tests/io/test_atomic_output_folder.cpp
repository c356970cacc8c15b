#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "io/atomic_output_folder.h"
#include "io/stop_signals.h"
#include "io_test_util.h"

namespace nvd::io {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Everything in `parent` except `keep`.
std::vector<std::string> siblingsOf(const fs::path& parent, const std::string& keep) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(parent))
    if (entry.path().filename() != keep) names.push_back(entry.path().filename().string());
  return names;
}

TEST(IoAtomicOutputFolder, CommitReplacesTheOlderFolderWhole) {
  ScratchDir dir;
  const fs::path out = dir.file("out");
  fs::create_directories(out);
  writeText(out / "old.txt", "old");
  {
    AtomicOutputFolder folder(out.string() + "/");  // "-o out/" names the folder out
    EXPECT_EQ(folder.temporary().parent_path(), fs::path(dir.file("")).parent_path());
    writeText(folder.temporary() / "new.txt", "new");
    EXPECT_EQ(readText(out / "old.txt"), "old");  // untouched until the commit
    folder.commit();
  }
  EXPECT_FALSE(fs::exists(out / "old.txt"));
  EXPECT_EQ(readText(out / "new.txt"), "new");
  EXPECT_TRUE(siblingsOf(dir.file(""), "out").empty());
}

TEST(IoAtomicOutputFolder, WithoutCommitTheOlderFolderStaysAndNothingIsLeftBeside) {
  ScratchDir dir;
  const fs::path out = dir.file("out");
  fs::create_directories(out);
  writeText(out / "old.txt", "old");
  try {
    AtomicOutputFolder folder(out.string());
    writeText(folder.temporary() / "half.txt", "half");
    throw std::runtime_error("a writer failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(readText(out / "old.txt"), "old");
  EXPECT_FALSE(fs::exists(out / "half.txt"));
  EXPECT_TRUE(siblingsOf(dir.file(""), "out").empty());
}

TEST(IoAtomicOutputFolder, StaleTemporariesOfEndedRunsGoLiveOnesStay) {
  ScratchDir dir;
  const fs::path parent = dir.file("");
  // A child that has ended and been waited for: its pid names no process any more.
  const pid_t ended = ::fork();
  if (ended == 0) ::_exit(0);
  ASSERT_GT(ended, 0);
  ASSERT_EQ(::waitpid(ended, nullptr, 0), ended);
  const std::string dead = "out.partial-" + std::to_string(ended);
  const std::string dead_old = "out.partial-old-" + std::to_string(ended);
  const std::string alive = "out.partial-old-" + std::to_string(::getppid());  // the test's parent runs
  const std::string not_ours = "out.partial-notes";
  for (const auto& name : {dead, dead_old, alive, not_ours}) fs::create_directories(parent / name);
  {
    AtomicOutputFolder folder(dir.file("out"));
    folder.commit();
  }
  EXPECT_FALSE(fs::exists(parent / dead));
  EXPECT_FALSE(fs::exists(parent / dead_old));
  EXPECT_TRUE(fs::exists(parent / alive));
  EXPECT_TRUE(fs::exists(parent / not_ours));
}

TEST(IoAtomicOutputFolder, RemovePartialFoldersTakesEveryTemporaryOfThatName) {
  ScratchDir dir;
  const fs::path parent = dir.file("");
  for (const auto& name : {"a.partial-1", "a.partial-old-2", "ab.partial-3", "a"}) fs::create_directories(parent / name);
  removePartialFolders(parent, "a");
  EXPECT_FALSE(fs::exists(parent / "a.partial-1"));
  EXPECT_FALSE(fs::exists(parent / "a.partial-old-2"));
  EXPECT_TRUE(fs::exists(parent / "ab.partial-3"));
  EXPECT_TRUE(fs::exists(parent / "a"));
}

// A caller with its own handler (as Python has) sees the stop: the temporary folder is gone,
// the older result untouched, and the checkpoint throws.
volatile sig_atomic_t g_seen_by_caller = 0;
void callerHandler(int signal_number) { g_seen_by_caller = signal_number; }

TEST(IoAtomicOutputFolder, AStopSignalRemovesTheTemporaryFolderAndReachesTheCaller) {
  struct sigaction mine {}, before {};
  mine.sa_handler = callerHandler;
  sigemptyset(&mine.sa_mask);
  ASSERT_EQ(sigaction(SIGTERM, &mine, &before), 0);
  ScratchDir dir;
  const fs::path out = dir.file("out");
  fs::create_directories(out);
  writeText(out / "old.txt", "old");
  {
    AtomicOutputFolder folder(out.string());
    folder.checkpoint();  // no signal yet: nothing happens
    std::raise(SIGTERM);
    EXPECT_EQ(g_seen_by_caller, 0);  // deferred while the folder is written
    EXPECT_EQ(caughtStopSignal(), SIGTERM);
    EXPECT_THROW(folder.checkpoint(), Error);
    EXPECT_EQ(g_seen_by_caller, SIGTERM);
    EXPECT_FALSE(fs::exists(folder.temporary()));
  }
  EXPECT_EQ(readText(out / "old.txt"), "old");
  EXPECT_TRUE(siblingsOf(dir.file(""), "out").empty());
  struct sigaction after {};
  ASSERT_EQ(sigaction(SIGTERM, &before, &after), 0);
  EXPECT_EQ(after.sa_handler, callerHandler);  // the caller's handler came back
}

}  // namespace
}  // namespace nvd::io
