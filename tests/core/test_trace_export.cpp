// Text exports: JSON Lines and JSON parse back to the same events, filters apply, the Chrome
// trace has one track per search context with spans and instants; and the `hyposcope trace` CLI
// (run through popen) prints, exports, bookmarks and refuses bad input with exit codes 1 and 2.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "cli_runner.hpp"
#include "hyposcope/trace/trace.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_json.hpp"
#include "trace_fixtures.hpp"

namespace hyposcope {
namespace {

using namespace hyposcope::testing;
using nlohmann::json;

Trace syntheticTrace() {
  SyntheticSearch search(31, SyntheticOptions{3, 200, 30});
  return Trace::fromEvents({{"problem", {{"name", "export"}}}, {"mode", "gegrh"}}, search.run(12000));
}

TEST(TraceExport, JsonlRoundTripsAndFilters) {
  const Trace t = syntheticTrace();
  std::stringstream all;
  writeTraceJsonl(all, t, {});
  std::string line;
  std::vector<Event> back;
  while (std::getline(all, line)) {
    const json j = json::parse(line);
    EXPECT_EQ(j["index"], back.size());
    auto e = eventFromJson(j);
    ASSERT_TRUE(e.ok()) << e.error().describe();
    back.push_back(*e);
  }
  EXPECT_EQ(firstDifference(t.events(), back), -1);

  TraceExportFilter f;
  f.from = 100;
  f.to = 5000;
  f.kinds = *parseEventKinds("node_expanded,solution_improved");
  std::stringstream some;
  writeTraceJsonl(some, t, f);
  std::size_t n = 0, want = 0;
  while (std::getline(some, line)) {
    const json j = json::parse(line);
    EXPECT_TRUE(j["kind"] == "node_expanded" || j["kind"] == "solution_improved") << line;
    EXPECT_GE(j["index"].get<std::size_t>(), 100u);
    EXPECT_LT(j["index"].get<std::size_t>(), 5000u);
    ++n;
  }
  for (std::size_t i = 100; i < 5000; ++i) want += f.kinds.test(t.events()[i].payload.index()) ? 1 : 0;
  EXPECT_EQ(n, want);
  EXPECT_GT(n, 0u);
}

TEST(TraceExport, JsonDocumentHasMetadataSummaryAndEvents) {
  const Trace t = syntheticTrace();
  const json doc = json::parse(traceToJson(t, {}).dump());
  EXPECT_EQ(doc["format"], "hyposcope-trace-json");
  EXPECT_EQ(doc["metadata"]["problem"]["name"], "export");
  EXPECT_EQ(doc["summary"]["events"], t.size());
  EXPECT_EQ(doc["summary"]["counts"]["edge_generated"], t.count(EventKind::EdgeGenerated));
  EXPECT_EQ(doc["summary"]["finishReason"], "time_limit");
  ASSERT_EQ(doc["events"].size(), t.size());
  EXPECT_EQ(doc["events"][0]["kind"], "search_started");
}

TEST(TraceExport, ChromeTraceHasATrackPerContext) {
  const Trace t = syntheticTrace();
  ASSERT_GT(t.contexts().size(), 3u);
  const json doc = json::parse(traceToChrome(t).dump());
  ASSERT_TRUE(doc["traceEvents"].is_array());
  std::map<int, std::string> threads;
  std::map<std::string, int> phases;
  std::set<int> spanTids;
  int iterations = 0;
  for (const json& e : doc["traceEvents"]) {
    const std::string ph = e["ph"];
    ++phases[ph];
    if (ph == "M" && e["name"] == "thread_name") threads[e["tid"].get<int>()] = e["args"]["name"];
    if (ph == "X") {
      spanTids.insert(e["tid"].get<int>());
      EXPECT_GE(e["dur"].get<double>(), 0.0);
      if (e["cat"] == "ara") ++iterations;
    }
    if (ph != "M") {
      EXPECT_TRUE(e.contains("ts")) << e.dump();
    }
  }
  EXPECT_EQ(threads.size(), t.contexts().size());
  EXPECT_EQ(threads[1], "main search");
  for (const auto& c : t.contexts()) {
    EXPECT_TRUE(spanTids.count(static_cast<int>(c.id) + 1)) << "no span on the track of context " << c.id;
  }
  EXPECT_EQ(iterations, static_cast<int>(t.count(EventKind::IterationStarted)));
  EXPECT_EQ(phases["i"], static_cast<int>(t.count(EventKind::GoalReached) + t.count(EventKind::DivergenceFound) + t.count(EventKind::GoalEdgeCostUpdated) + t.count(EventKind::GraphRevised) + t.count(EventKind::SolutionImproved) + 1));
  EXPECT_GT(phases["C"], 1);
}

// ---- the CLI -------------------------------------------------------------------------------------

using testing::CliRun;

CliRun cli(const std::string& args) { return testing::runCli(args, "2>/dev/null"); }

std::filesystem::path writeFile(const Trace& t, const std::string& name) {
  const auto path = tempTracePath(name);
  auto sink = TraceFileSink::create(path, t.metadata(), TraceWriteOptions{1024});
  EXPECT_TRUE(sink.ok());
  for (const Event& e : t.events()) (*sink)->record(e);
  EXPECT_TRUE((*sink)->close().ok());
  return path;
}

TEST(TraceCli, InfoPrintsTheSummary) {
  const Trace t = syntheticTrace();
  const auto path = writeFile(t, "cli_info");
  const CliRun text = cli("trace info " + path.string());
  ASSERT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("format version:  " + std::to_string(kTraceFormatVersion)), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("problem:         export"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("recovered:       no"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("edge_generated          " + std::to_string(t.count(EventKind::EdgeGenerated))), std::string::npos) << text.out;
  const CliRun j = cli("trace info --json " + path.string());
  ASSERT_EQ(j.code, 0);
  const json s = json::parse(j.out);
  EXPECT_EQ(s["events"], t.size());
  EXPECT_EQ(s["contexts"].size(), t.contexts().size());
  EXPECT_EQ(s["recovered"], false);
  EXPECT_EQ(cli("trace info --help").code, 0);
  EXPECT_EQ(cli("trace --help").code, 0);
}

TEST(TraceCli, ExportsEachFormat) {
  const Trace t = syntheticTrace();
  const auto path = writeFile(t, "cli_export");
  const CliRun jsonl = cli("trace export " + path.string() + " --format jsonl --kinds solution_improved,goal_reached");
  ASSERT_EQ(jsonl.code, 0);
  std::stringstream lines(jsonl.out);
  std::string line;
  std::size_t n = 0;
  while (std::getline(lines, line)) {
    const json j = json::parse(line);
    EXPECT_TRUE(j["kind"] == "solution_improved" || j["kind"] == "goal_reached");
    ++n;
  }
  EXPECT_EQ(n, t.count(EventKind::GoalReached) + t.count(EventKind::SolutionImproved));
  const CliRun doc = cli("trace export " + path.string() + " --format json --from 10 --to 20");
  ASSERT_EQ(doc.code, 0);
  EXPECT_EQ(json::parse(doc.out)["events"].size(), 10u);
  const auto chromePath = tempTracePath("cli_chrome").replace_extension(".json");
  const CliRun chrome = cli("trace export " + path.string() + " --format chrome -o " + chromePath.string());
  ASSERT_EQ(chrome.code, 0);
  EXPECT_TRUE(chrome.out.empty());
  const auto bytes = readBytes(chromePath);
  const json c = json::parse(bytes.begin(), bytes.end());
  EXPECT_GT(c["traceEvents"].size(), t.contexts().size());
  EXPECT_EQ(cli("trace export --help").code, 0);
}

TEST(TraceCli, RefusesBadInputWithExitCodes) {
  const Trace t = syntheticTrace();
  const auto path = writeFile(t, "cli_bad");
  EXPECT_EQ(cli("trace export " + path.string() + " --format jsonl --kinds node_exploded").code, 2);
  EXPECT_EQ(cli("trace export " + path.string() + " --format jsonl --from 9 --to 3").code, 2);
  EXPECT_EQ(cli("trace export " + path.string() + " --format xml").code, 2);
  EXPECT_EQ(cli("trace export " + path.string() + " --format jsonl --from x").code, 2);
  EXPECT_EQ(cli("trace info").code, 2);
  EXPECT_EQ(cli("trace frobnicate").code, 2);
  EXPECT_EQ(cli("trace info /nonexistent/trace.hpstrace").code, 1);
  const auto junk = tempTracePath("cli_junk");
  writeBytes(junk, {'n', 'o', 't', ' ', 'a', ' ', 't', 'r', 'a', 'c', 'e'});
  EXPECT_EQ(cli("trace info " + junk.string()).code, 1);
  EXPECT_EQ(cli("trace bookmark " + path.string() + " x -4").code, 2);
  EXPECT_EQ(cli("trace bookmark " + path.string() + " x 999999999").code, 1);
}

TEST(TraceCli, BookmarksAppendAndList) {
  const Trace t = syntheticTrace();
  const auto path = writeFile(t, "cli_marks");
  EXPECT_EQ(cli("trace bookmark " + path.string() + " start 0").code, 0);
  EXPECT_EQ(cli("trace bookmark " + path.string() + " \"late one\" 1234").code, 0);
  const CliRun list = cli("trace bookmarks " + path.string());
  ASSERT_EQ(list.code, 0);
  EXPECT_EQ(list.out, "0\tstart\n1234\tlate one\n");
  auto file = TraceFile::open(path);
  ASSERT_TRUE(file.ok());
  EXPECT_EQ(firstDifference(t.events(), *file->readAll()), -1);
}

}  // namespace
}  // namespace hyposcope
