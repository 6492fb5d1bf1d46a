// A writer killed mid-search: a forked child records a deterministic event stream through
// TraceFileSink and reports each flushed chunk over a pipe; the parent SIGKILLs it, then opens the
// file, which must be recovered by scanning with every complete chunk equal to what the child wrote.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "hyposcope/trace/trace.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "trace_fixtures.hpp"

namespace hyposcope {
namespace {

using namespace hyposcope::testing;

constexpr std::uint64_t kSeed = 77;
constexpr std::uint32_t kChunk = 512;

// The child: record events forever, or (stopAfterChunks != 0) exactly that many chunks plus half
// a chunk, then wait until the writer's worker has flushed those chunks and sleep. The flushed
// chunk count goes to `fd` whenever it changes.
[[noreturn]] void childWriter(const std::filesystem::path& path, int fd, std::size_t stopAfterChunks) {
  auto sink = TraceFileSink::create(path, nlohmann::json{{"problem", {{"name", "killed"}}}}, TraceWriteOptions{kChunk});
  if (!sink) _exit(3);
  SyntheticSearch search(kSeed);
  std::size_t reported = 0;
  auto report = [&] {
    if ((*sink)->chunksWritten() == reported) return;
    reported = (*sink)->chunksWritten();
    const std::uint32_t n = static_cast<std::uint32_t>(reported);
    if (::write(fd, &n, sizeof n) != sizeof n) _exit(4);
  };
  const std::uint64_t limit = stopAfterChunks * kChunk + kChunk / 2;
  for (std::uint64_t i = 0; stopAfterChunks == 0 || i < limit; ++i) {
    (*sink)->record(search.next());
    report();
  }
  for (;;) {  // half a chunk stays buffered in memory, never flushed
    report();
    ::usleep(1000);
  }
}

struct Killed {
  std::filesystem::path path;
  std::uint32_t reportedChunks = 0;
};

Killed runAndKill(const std::string& name, std::size_t stopAfterChunks, std::uint32_t killAfterChunks) {
  Killed k{tempTracePath(name), 0};
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    childWriter(k.path, fds[1], stopAfterChunks);
  }
  ::close(fds[1]);
  std::uint32_t n = 0;
  while (k.reportedChunks < killAfterChunks && ::read(fds[0], &n, sizeof n) == sizeof n) k.reportedChunks = n;
  if (stopAfterChunks != 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child must die by SIGKILL";
  // Chunks the child flushed after its last report that the parent had read.
  while (::read(fds[0], &n, sizeof n) == sizeof n) k.reportedChunks = n;
  ::close(fds[0]);
  return k;
}

TEST(TraceRecovery, KilledWhileIdleRecoversExactlyTheFlushedChunks) {
  const Killed k = runAndKill("killed_idle", 4, 4);
  ASSERT_EQ(k.reportedChunks, 4u);
  auto file = TraceFile::open(k.path);
  ASSERT_TRUE(file.ok()) << file.error().describe();
  EXPECT_TRUE(file->recovered());
  EXPECT_EQ(file->chunks().size(), 4u);
  EXPECT_EQ(file->eventCount(), 4u * kChunk);
  const std::string& msg = file->recoveryMessage();
  EXPECT_NE(msg.find("footer missing"), std::string::npos) << msg;
  EXPECT_NE(msg.find("recovered 4 chunks"), std::string::npos) << msg;
  EXPECT_NE(msg.find("last complete event seq " + std::to_string(4 * kChunk - 1)), std::string::npos) << msg;
  EXPECT_EQ(file->metadata()["problem"]["name"], "killed");
  SyntheticSearch again(kSeed);
  const auto want = again.take(4 * kChunk);
  auto got = file->readAll();
  ASSERT_TRUE(got.ok()) << got.error().describe();
  EXPECT_EQ(firstDifference(want, *got), -1);
  // The Trace model carries the flag to every front end.
  auto trace = Trace::load(k.path);
  ASSERT_TRUE(trace.ok());
  EXPECT_TRUE(trace->origin().recovered);
}

TEST(TraceRecovery, KilledMidWriteRecoversEveryCompleteChunk) {
  // The child writes flat out; the kill may land inside a chunk's write.
  for (int round = 0; round < 3; ++round) {
    const Killed k = runAndKill("killed_busy_" + std::to_string(round), 0, 6 + 3 * round);
    auto file = TraceFile::open(k.path);
    ASSERT_TRUE(file.ok()) << file.error().describe();
    EXPECT_TRUE(file->recovered());
    EXPECT_GE(file->chunks().size(), k.reportedChunks);
    // No upper bound from the reports: the worker writes queued chunks while the recording thread
    // is descheduled (a loaded machine), so many may land unreported; the check that matters is
    // below: whatever was recovered is exactly the stream's prefix, chunk for chunk.
    SyntheticSearch again(kSeed);
    const auto want = again.take(file->chunks().size() * kChunk);
    auto got = file->readAll();
    ASSERT_TRUE(got.ok()) << got.error().describe();
    EXPECT_EQ(got->size(), want.size());
    EXPECT_EQ(firstDifference(want, *got), -1);
  }
}

}  // namespace
}  // namespace hyposcope
