// `hyposcope trace state` and `trace diff` end to end: plan the demo through the CLI, then ask
// for states and a diff, and check them against the Replay API on the same files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "hyposcope/trace/replay.hpp"
#include "hyposcope/trace/trace.hpp"

namespace hyposcope {
namespace {

using nlohmann::json;

using testing::CliRun;

CliRun cli(const std::string& args, bool withStderr = false) {
  return testing::runCli(args, withStderr ? "2>&1" : "2>/dev/null");
}

class TraceStateCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("hyposcope_state_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    const std::string problem = std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/demo/demo-d00_c03.json";
    // An expansion-free time limit would make the traces machine dependent; the demo solves to
    // optimality well inside 30 s, so the traces are the same on every machine.
    ASSERT_EQ(cli("plan " + problem + " --mode sh --time-limit 30 --trace " + (dir_ / "sh.hpstrace").string()).code, 0);
    ASSERT_EQ(cli("plan " + problem + " --mode gegrh --time-limit 30 --trace " + (dir_ / "gegrh.hpstrace").string()).code, 0);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static std::string path(const char* name) { return (dir_ / name).string(); }
  static inline std::filesystem::path dir_;
};

TEST_F(TraceStateCli, JsonStateEqualsTheReplayApi) {
  auto trace = Trace::load(path("gegrh.hpstrace"));
  ASSERT_TRUE(trace.ok());
  Replay replay(*trace);
  const std::uint64_t k = trace->size() / 3;
  const CliRun r = cli("trace state " + path("gegrh.hpstrace") + " --step " + std::to_string(k) + " --json --open 7");
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(r.out);
  auto s = replay.stateAt(k);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(j["step"], k);
  EXPECT_EQ(j["mode"], "gegrh");
  EXPECT_EQ(j["epsilon"], s->epsilon());
  EXPECT_EQ(j["contexts"][0]["nodes"], s->nodeCount(0));
  const auto open = s->openList(0, 7);
  ASSERT_EQ(j["contexts"][0]["open"].size(), open.size());
  for (std::size_t i = 0; i < open.size(); ++i) EXPECT_EQ(j["contexts"][0]["open"][i]["id"], open[i]);

  const CliRun last = cli("trace state " + path("gegrh.hpstrace") + " --last --json --open 0");
  ASSERT_EQ(last.code, 0);
  const json lj = json::parse(last.out);
  ASSERT_NE(trace->finalSolution(), nullptr);
  EXPECT_EQ(lj["bestSolution"]["cost"], trace->finalSolution()->cost);
  EXPECT_EQ(lj["contexts"][0]["open"].size(), lj["contexts"][0]["openSize"]);

  const CliRun text = cli("trace state " + path("gegrh.hpstrace") + " --step " + std::to_string(k));
  ASSERT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("open list"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("hypothesis 0:"), std::string::npos) << text.out;
}

TEST_F(TraceStateCli, DiffNamesBothModesAndTheirSolutions) {
  const CliRun r = cli("trace diff " + path("sh.hpstrace") + " " + path("gegrh.hpstrace") + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["a"]["mode"], "sh");
  EXPECT_EQ(j["b"]["mode"], "gegrh");
  auto a = Trace::load(path("sh.hpstrace"));
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(j["a"]["expansions"], a->count(EventKind::NodeExpanded));
  EXPECT_FALSE(j["a"]["solution"].is_null());
  const CliRun text = cli("trace diff " + path("sh.hpstrace") + " " + path("gegrh.hpstrace"));
  ASSERT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("expanded by both"), std::string::npos);
}

TEST_F(TraceStateCli, BadInputGetsAClearMessageAndExitCode) {
  const CliRun beyond = cli("trace state " + path("sh.hpstrace") + " --step 999999999", true);
  EXPECT_EQ(beyond.code, 1);
  EXPECT_NE(beyond.out.find("beyond the trace"), std::string::npos) << beyond.out;
  EXPECT_EQ(cli("trace state " + path("sh.hpstrace")).code, 2) << "no step given";
  EXPECT_EQ(cli("trace state " + path("sh.hpstrace") + " --step 3 --last").code, 2);
  EXPECT_EQ(cli("trace state " + path("sh.hpstrace") + " --step -3").code, 2);
  EXPECT_EQ(cli("trace state " + path("sh.hpstrace") + " --step x").code, 2);
  const CliRun noMark = cli("trace state " + path("sh.hpstrace") + " --bookmark nope", true);
  EXPECT_EQ(noMark.code, 1);
  EXPECT_NE(noMark.out.find("no bookmark named 'nope'"), std::string::npos) << noMark.out;
  EXPECT_EQ(cli("trace state /nonexistent.hpstrace --last").code, 1);
  EXPECT_EQ(cli("trace diff " + path("sh.hpstrace")).code, 2);
  EXPECT_EQ(cli("trace state --help").code, 0);
  EXPECT_EQ(cli("trace diff --help").code, 0);
  // Bookmarks name steps: the state at a bookmark is the state at its index.
  ASSERT_EQ(cli("trace bookmark " + path("sh.hpstrace") + " here 42").code, 0);
  const CliRun marked = cli("trace state " + path("sh.hpstrace") + " --bookmark here --json");
  ASSERT_EQ(marked.code, 0);
  EXPECT_EQ(json::parse(marked.out)["step"], 42);
}

}  // namespace
}  // namespace hyposcope
