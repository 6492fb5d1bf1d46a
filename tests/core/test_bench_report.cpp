// The benchmark's outputs on results made by hand: the CSV columns and quoting, the JSON schema
// and its round trip and error messages, the Markdown table values, and the SVG box plots.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "bench_fixtures.hpp"
#include "hyposcope/bench/benchmark.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;

const char* const kTrickyError = "bad \"file\", a|b";

RunRecord solvedRun(std::size_t i, Mode mode, int hyps, double planning, double duration) {
  RunRecord r;
  r.problemIndex = i;
  r.problem = "p" + std::to_string(i) + ".json";
  r.name = "p" + std::to_string(i);
  r.mode = mode;
  r.hypotheses = hyps;
  r.status = "optimal";
  r.solved = true;
  r.planningTime = planning;
  r.timeToFirstSolution = planning / 2;
  r.pathDuration = duration;
  r.searchCost = duration + 1;
  r.epsilon = 1.0;
  r.expansions = 100 * (i + 1);
  r.reroutes = mode == Mode::GEGRH ? 2 : 0;
  r.iterations = 3;
  return r;
}

// SH: planning 1..5 s, durations 10..50 s. VEH (2 maps): durations 10, 11, 12, 13 and an
// outlier 100. GEGRH (2 maps): problem 0 could not be read, problem 1 ran out of time, 2..4 solved.
BenchResults handMade() {
  BenchResults r;
  r.datasetName = "hand, made";
  r.datasetPath = "/data/hand";
  r.datasetProblems = 5;
  r.settings.modes = {Mode::SH, Mode::VEH, Mode::GEGRH};
  r.settings.hypotheses = {2};
  r.settings.timeLimit = 1.0;
  r.settings.epsilon = 2.0;
  RunEnvironment e;
  e.machine = {"Test CPU @ 1GHz", 4, 8ull << 30, "host"};
  e.version = "0.1.0";
  e.gitRev = "abc123def456";
  e.buildType = "Release";
  e.compiler = "gcc 12";
  e.date = "2025-01-02T03:04:05Z";
  e.command = "hyposcope bench hand --modes sh,veh,gegrh";
  e.wallTime = 12.5;
  r.sources.push_back(e);
  const double veh[] = {10, 11, 12, 13, 100};
  for (std::size_t i = 0; i < 5; ++i) {
    r.runs.push_back(
        solvedRun(i, Mode::SH, 1, 1.0 + static_cast<double>(i), 10.0 * static_cast<double>(i + 1)));
    r.runs.push_back(solvedRun(i, Mode::VEH, 2, 0.5, veh[i]));
    if (i == 0) {
      RunRecord x;
      x.problemIndex = 0;
      x.problem = "p0.json";
      x.mode = Mode::GEGRH;
      x.hypotheses = 2;
      x.status = "error";
      x.error = kTrickyError;
      r.runs.push_back(x);
    } else if (i == 1) {
      RunRecord x = solvedRun(1, Mode::GEGRH, 2, 1.0, 0);
      x.status = "time_limit_no_solution";
      x.solved = false;
      x.timeLimitHit = true;
      x.pathDuration = x.searchCost = x.epsilon = 0;
      x.timeToFirstSolution = -1;
      x.error = "the deadline passed before any solution was found";
      r.runs.push_back(x);
    } else {
      r.runs.push_back(solvedRun(i, Mode::GEGRH, 2, 0.25, 18.0 + static_cast<double>(i)));
    }
  }
  sortRuns(r.runs, r.settings);
  return r;
}

// Splits one CSV line, honouring RFC 4180 quotes.
std::vector<std::string> csvSplit(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(BenchCsv, OneRowPerRunWithTheDocumentedColumns) {
  const BenchResults r = handMade();
  std::istringstream in(benchCsv(r));
  std::string line;
  std::vector<std::string> comments;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) comments.push_back(line);
  ASSERT_GE(comments.size(), 3u);
  EXPECT_NE(comments[0].find("hyposcope-bench 1"), std::string::npos);
  const std::string meta = comments[1] + comments[2];
  for (const char* s : {"Test CPU @ 1GHz", "4 logical CPUs", "8.0 GiB", "abc123def456", "Release",
                        "2025-01-02T03:04:05Z", "--modes sh,veh,gegrh"}) {
    EXPECT_NE(meta.find(s), std::string::npos) << s;
  }
  EXPECT_EQ(
      line,
      "problem_index,problem,name,mode,hypotheses,status,solved,time_limit_hit,planning_time,"
      "time_to_first_solution,path_duration,search_cost,epsilon,expansions,reroute_expansions,"
      "generated,reroutes,failed_reroutes,revisions,iterations,error");
  const auto header = csvSplit(line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) rows.push_back(csvSplit(line));
  ASSERT_EQ(rows.size(), r.runs.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), header.size()) << "row " << i;
    EXPECT_EQ(rows[i][0], std::to_string(r.runs[i].problemIndex));
    EXPECT_EQ(rows[i][3], std::string(modeName(r.runs[i].mode)));
    EXPECT_EQ(rows[i][5], r.runs[i].status);
    EXPECT_EQ(rows[i][20], r.runs[i].error);
    if (r.runs[i].solved) {
      EXPECT_EQ(std::stod(rows[i][10]), r.runs[i].pathDuration);  // round-trip precision
    } else {
      EXPECT_EQ(rows[i][10], "");  // no path duration without a solution
    }
  }
  // Row 2 is GEGRH on p0: the error with a quote, a comma and a bar survives quoting.
  EXPECT_EQ(rows[2][3], "gegrh");
  EXPECT_EQ(rows[2][20], kTrickyError);
}

TEST(BenchJson, SchemaKeysAsDocumented) {
  const BenchResults r = handMade();
  const auto j = nlohmann::json::parse(benchJson(r));
  std::set<std::string> top;
  for (const auto& item : j.items()) top.insert(item.key());
  EXPECT_EQ(top, (std::set<std::string>{"format", "version", "dataset", "settings",
                                        "timing_comparable", "sources", "runs", "summary"}));
  EXPECT_EQ(j["format"], "hyposcope-bench");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["dataset"]["problems"], 5);
  EXPECT_EQ(j["settings"]["modes"], (nlohmann::json{"sh", "veh", "gegrh"}));
  EXPECT_EQ(j["sources"][0]["machine"]["ram_bytes"], 8ull << 30);
  EXPECT_EQ(j["sources"][0]["build"]["git_rev"], "abc123def456");
  ASSERT_EQ(j["runs"].size(), 15u);
  std::set<std::string> runKeys;
  for (const auto& item : j["runs"][0].items()) runKeys.insert(item.key());
  EXPECT_EQ(runKeys.size(), 21u);
  EXPECT_TRUE(j["runs"][2]["path_duration"].is_null());  // the error run
  ASSERT_EQ(j["summary"].size(), 3u);
  const auto& sh = j["summary"][0];
  EXPECT_EQ(sh["mode"], "sh");
  EXPECT_EQ(sh["hypotheses"], 1);
  EXPECT_NEAR(sh["planning_time"]["mean"].get<double>(), 3.0, 1e-12);
  EXPECT_NEAR(sh["planning_time"]["ci95"].get<double>(), 1.963243, 1e-6);
  EXPECT_NEAR(sh["path_duration"]["ci95"].get<double>(), 19.632432, 1e-5);
  const auto& gegrh = j["summary"][2];
  EXPECT_EQ(gegrh["runs"], 5);
  EXPECT_EQ(gegrh["solved"], 3);
  EXPECT_EQ(gegrh["errors"], 1);
  EXPECT_EQ(gegrh["time_limit_hits"], 1);
  EXPECT_NEAR(gegrh["success_rate"].get<double>(), 0.6, 1e-12);
  EXPECT_EQ(gegrh["planning_time"]["n"], 4);
}

TEST(BenchJson, RoundTripIsExact) {
  const BenchResults r = handMade();
  auto back = parseBenchJson(benchJson(r), "results.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->datasetName, r.datasetName);
  EXPECT_EQ(back->datasetPath, r.datasetPath);
  EXPECT_EQ(back->datasetProblems, r.datasetProblems);
  EXPECT_EQ(back->settings, r.settings);
  EXPECT_EQ(back->sources, r.sources);
  EXPECT_EQ(back->runs, r.runs);
  EXPECT_EQ(benchJson(*back), benchJson(r));
}

TEST(BenchJson, BytesThatAreNotUtf8AreReplacedNotThrown) {
  BenchResults r = handMade();
  r.runs[2].error = "cannot open maps/\xff\xfe.png";
  std::string text;
  ASSERT_NO_THROW(text = benchJson(r));
  auto back = parseBenchJson(text, "x.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->runs[2].error.rfind("cannot open maps/", 0), 0u);
}

TEST(BenchJson, BadFilesGiveErrorsNamingFileAndField) {
  const std::string good = benchJson(handMade());
  auto edit = [&](const std::function<void(nlohmann::json&)>& f) {
    auto j = nlohmann::json::parse(good);
    f(j);
    return parseBenchJson(j.dump(), "shard3/results.json");
  };
  auto version = edit([](auto& j) { j["version"] = 2; });
  ASSERT_FALSE(version.ok());
  EXPECT_EQ(version.error().kind, ErrorKind::Version);
  EXPECT_NE(version.error().message.find("shard3/results.json"), std::string::npos);
  auto format = edit([](auto& j) { j["format"] = "hyposcope-problem"; });
  ASSERT_FALSE(format.ok());
  EXPECT_EQ(format.error().kind, ErrorKind::Version);

  const std::pair<std::function<void(nlohmann::json&)>, std::string> cases[] = {
      {[](auto& j) { j["runs"][1]["mode"] = "xx"; }, "runs[1].mode"},
      {[](auto& j) { j["runs"][0].erase("solved"); }, "runs[0].solved"},
      {[](auto& j) { j["runs"][0]["expansions"] = -3; }, "runs[0].expansions"},
      {[](auto& j) { j["runs"][0]["planning_time"] = "fast"; }, "runs[0].planning_time"},
      {[](auto& j) { j["runs"][0]["hypotheses"] = 9; }, "runs[0].hypotheses"},
      {[](auto& j) { j["runs"][0]["extra"] = 1; }, "runs[0].extra"},
      {[](auto& j) { j["runs"][3] = 7; }, "runs[3]"},
      {[](auto& j) {
         j["settings"]["modes"] = {"sh", "sh"};
       },
       "settings.modes"},
      {[](auto& j) { j["sources"][0]["shard"]["index"] = 5; }, "sources[0].shard.index"},
      {[](auto& j) { j.erase("dataset"); }, "dataset"},
  };
  for (const auto& [f, field] : cases) {
    auto r = edit(f);
    ASSERT_FALSE(r.ok()) << field;
    EXPECT_NE(r.error().message.find("shard3/results.json: " + field), std::string::npos)
        << field << ": " << r.error().message;
  }
  auto notJson = parseBenchJson("{\"format\": ", "x.json");
  ASSERT_FALSE(notJson.ok());
  EXPECT_EQ(notJson.error().kind, ErrorKind::Parse);
  auto missing = readBenchJson("/nonexistent/results.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/nonexistent/results.json"), std::string::npos);
}

TEST(BenchMarkdown, TableShapedLikeThePapers) {
  const std::string md = benchMarkdown(handMade());
  EXPECT_NE(md.find("## 2 hypotheses"), std::string::npos);
  EXPECT_NE(md.find("| Average | SH (newest map) | VEH | GEGRH |"), std::string::npos);
  // Means and half-widths worked by hand (see test_bench_stats): 3 ± 1.963, 30 ± 19.632.
  EXPECT_NE(md.find("| Planning time (s) | 3.000 ± 1.963 | 0.500 ± 0.000 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| Path duration (s) | 30.00 ± 19.63 | 29.20 ± "), std::string::npos) << md;
  EXPECT_NE(md.find("| Solved | 5/5 (100.0%) | 5/5 (100.0%) | 3/5 (60.0%) |"), std::string::npos);
  EXPECT_NE(md.find("| Time-limit hits | 0 | 0 | 1 |"), std::string::npos);
  EXPECT_NE(md.find("| Errors | 0 | 0 | 1 |"), std::string::npos);
  EXPECT_NE(md.find("| Reroutes | 0.0 ± 0.0 | 0.0 ± 0.0 | 2.0 ± 0.0 |"), std::string::npos) << md;
  // The unsolved runs are listed, the bar in the message escaped.
  EXPECT_NE(md.find("bad \"file\", a\\|b"), std::string::npos);
  EXPECT_NE(md.find("time_limit_no_solution"), std::string::npos);
  EXPECT_NE(md.find("abc123def456"), std::string::npos);
  EXPECT_EQ(md.find("not for comparison"), std::string::npos);
}

TEST(BenchSvg, OneBoxPerGroupWithMedianWhiskersAndOutliers) {
  const BenchResults r = handMade();
  const std::string pd = benchBoxPlotSvg(r, BoxPlotMetric::PathDuration);
  const std::string pt = benchBoxPlotSvg(r, BoxPlotMetric::PlanningTime);
  for (const std::string* svg : {&pd, &pt}) {
    EXPECT_EQ(svg->rfind("<svg", 0), 0u);
    EXPECT_EQ(count(*svg, "<g"), count(*svg, "</g>"));
    EXPECT_EQ(count(*svg, "<g class=\"box\""), 3u);
    EXPECT_EQ(count(*svg, "class=\"median\""), 3u);
    EXPECT_EQ(count(*svg, "class=\"iqr\""), 3u);
    EXPECT_EQ(count(*svg, "class=\"whisker\""), 6u);
    EXPECT_NE(svg->find("abc123def456"), std::string::npos);
    EXPECT_NE(svg->find("hand, made"), std::string::npos);
  }
  // Path duration: VEH's 100 s is the only point beyond 1.5 IQR; GEGRH counts its 3 solved runs.
  EXPECT_EQ(count(pd, "class=\"outlier\""), 1u);
  EXPECT_NE(pd.find("data-mode=\"gegrh\" data-hypotheses=\"2\" data-n=\"3\""), std::string::npos);
  EXPECT_NE(pd.find(">Path duration (s)<"), std::string::npos);
  EXPECT_EQ(pd.find("class=\"time-limit\""), std::string::npos);
  // Planning time reaches the 1 s limit, which is drawn; GEGRH's 4 runs that planned.
  EXPECT_NE(pt.find("class=\"time-limit\""), std::string::npos);
  EXPECT_NE(pt.find("data-mode=\"gegrh\" data-hypotheses=\"2\" data-n=\"4\""), std::string::npos);
}

TEST(BenchOutputs, WritesAllFiveFiles) {
  testing::TempDir dir("bench_outputs");
  const fs::path out = dir.path() / "a" / "b";
  ASSERT_TRUE(writeBenchOutputs(handMade(), out).ok());
  for (const char* f : {kBenchJsonFile, kBenchCsvFile, kBenchMarkdownFile, kBenchPathDurationSvg,
                        kBenchPlanningTimeSvg}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  auto back = readBenchJson(out / kBenchJsonFile);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->runs, handMade().runs);
  // A path that cannot be a folder is an error, not a crash.
  testing::writeAll(dir.path() / "file", "x");
  EXPECT_FALSE(writeBenchOutputs(handMade(), dir.path() / "file" / "sub").ok());
}

}  // namespace
}  // namespace hyposcope
