// The benchmark's JSON file (format "hyposcope-bench", version 1; schema in docs/benchmark.md):
// written by `hyposcope bench`, read back by `hyposcope bench merge`.
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "bench/json_fields.hpp"
#include "hyposcope/bench/benchmark.hpp"
#include "base/json_io.hpp"

namespace hyposcope {
namespace {

using benchjson::FieldReader;
using benchjson::json;
using benchjson::number;
using benchjson::ojson;
using benchjson::sampleJson;

}  // namespace

namespace benchjson {

ojson number(double v) {
  return std::isfinite(v) ? ojson(v) : ojson(nullptr);
}

ojson sampleJson(const SampleSummary& s) {
  return {{"n", s.n},
          {"mean", number(s.mean)},
          {"stddev", number(s.stddev)},
          {"ci95", number(s.ci95)},
          {"min", number(s.min)},
          {"q1", number(s.q1)},
          {"median", number(s.median)},
          {"q3", number(s.q3)},
          {"max", number(s.max)}};
}


ojson runJson(const RunRecord& r) {
  return {{"problem_index", r.problemIndex},
          {"problem", r.problem},
          {"name", r.name},
          {"mode", std::string(modeName(r.mode))},
          {"hypotheses", r.hypotheses},
          {"status", r.status},
          {"solved", r.solved},
          {"time_limit_hit", r.timeLimitHit},
          {"planning_time", r.planningTime},
          {"time_to_first_solution",
           r.timeToFirstSolution >= 0 ? ojson(r.timeToFirstSolution) : ojson(nullptr)},
          {"path_duration", r.solved ? ojson(r.pathDuration) : ojson(nullptr)},
          {"search_cost", r.solved ? ojson(r.searchCost) : ojson(nullptr)},
          {"epsilon", r.solved ? ojson(r.epsilon) : ojson(nullptr)},
          {"expansions", r.expansions},
          {"reroute_expansions", r.rerouteExpansions},
          {"generated", r.generated},
          {"reroutes", r.reroutes},
          {"failed_reroutes", r.failedReroutes},
          {"revisions", r.revisions},
          {"iterations", r.iterations},
          {"error", r.error}};
}

ojson sourceJson(const RunEnvironment& e) {
  return {{"machine",
           {{"cpu", e.machine.cpu},
            {"cores", e.machine.cores},
            {"ram_bytes", e.machine.ramBytes},
            {"hostname", e.machine.hostname}}},
          {"build",
           {{"version", e.version},
            {"git_rev", e.gitRev},
            {"build_type", e.buildType},
            {"compiler", e.compiler}}},
          {"date", e.date},
          {"command", e.command},
          {"shard", {{"index", e.shard.index}, {"count", e.shard.count}}},
          {"jobs", e.jobs},
          {"wall_time", e.wallTime}};
}

RunRecord parseRun(FieldReader& f, const json& j, const std::string& where) {
  f.keys(j,
         {"problem_index",
          "problem",
          "name",
          "mode",
          "hypotheses",
          "status",
          "solved",
          "time_limit_hit",
          "planning_time",
          "time_to_first_solution",
          "path_duration",
          "search_cost",
          "epsilon",
          "expansions",
          "reroute_expansions",
          "generated",
          "reroutes",
          "failed_reroutes",
          "revisions",
          "iterations",
          "error"},
         where);
  RunRecord r;
  r.problemIndex = f.count(j, "problem_index", where);
  r.problem = f.str(j, "problem", where);
  r.name = f.str(j, "name", where);
  const std::string mode = f.str(j, "mode", where);
  if (!f.error()) {
    auto m = parseMode(mode);
    if (!m.ok())
      f.fail(where, "mode", m.error().message);
    else
      r.mode = *m;
  }
  const std::uint64_t h = f.count(j, "hypotheses", where);
  if (!f.error() && (h < 1 || h > kMaxHypotheses)) f.fail(where, "hypotheses", "expected 1..8");
  r.hypotheses = static_cast<int>(h);
  r.status = f.str(j, "status", where);
  r.solved = f.boolean(j, "solved", where);
  r.timeLimitHit = f.boolean(j, "time_limit_hit", where);
  r.planningTime = f.num(j, "planning_time", where);
  r.timeToFirstSolution = f.num(j, "time_to_first_solution", where, -1.0);
  r.pathDuration = f.num(j, "path_duration", where, 0.0);
  r.searchCost = f.num(j, "search_cost", where, 0.0);
  r.epsilon = f.num(j, "epsilon", where, 0.0);
  r.expansions = f.count(j, "expansions", where);
  r.rerouteExpansions = f.count(j, "reroute_expansions", where);
  r.generated = f.count(j, "generated", where);
  r.reroutes = f.count(j, "reroutes", where);
  r.failedReroutes = f.count(j, "failed_reroutes", where);
  r.revisions = f.count(j, "revisions", where);
  r.iterations = static_cast<std::uint32_t>(f.count(j, "iterations", where));
  r.error = f.str(j, "error", where);
  return r;
}

RunEnvironment parseSource(FieldReader& f, const json& j, const std::string& where) {
  RunEnvironment e;
  f.keys(j, {"machine", "build", "date", "command", "shard", "jobs", "wall_time"}, where);
  if (const json* m = f.object(j, "machine", where)) {
    const std::string w = where + ".machine";
    f.keys(*m, {"cpu", "cores", "ram_bytes", "hostname"}, w);
    e.machine.cpu = f.str(*m, "cpu", w);
    e.machine.cores = static_cast<unsigned>(f.count(*m, "cores", w));
    e.machine.ramBytes = f.count(*m, "ram_bytes", w);
    e.machine.hostname = f.str(*m, "hostname", w);
  }
  if (const json* b = f.object(j, "build", where)) {
    const std::string w = where + ".build";
    f.keys(*b, {"version", "git_rev", "build_type", "compiler"}, w);
    e.version = f.str(*b, "version", w);
    e.gitRev = f.str(*b, "git_rev", w);
    e.buildType = f.str(*b, "build_type", w);
    e.compiler = f.str(*b, "compiler", w);
  }
  e.date = f.str(j, "date", where);
  e.command = f.str(j, "command", where);
  if (const json* s = f.object(j, "shard", where)) {
    const std::string w = where + ".shard";
    f.keys(*s, {"index", "count"}, w);
    e.shard.index = f.count(*s, "index", w);
    e.shard.count = f.count(*s, "count", w);
    if (!f.error() && e.shard.index >= e.shard.count) f.fail(w, "index", "must be below count");
  }
  e.jobs = static_cast<int>(f.count(j, "jobs", where));
  e.wallTime = f.num(j, "wall_time", where);
  return e;
}

ojson settingsJson(const BenchSettings& settings) {
  ojson modes = ojson::array();
  for (Mode m : settings.modes) modes.push_back(std::string(modeName(m)));
  return {{"modes", modes},
          {"hypotheses", settings.hypotheses},
          {"time_limit", settings.timeLimit},
          {"epsilon", settings.epsilon}};
}

BenchSettings parseSettings(FieldReader& f, const json& s, const std::string& where) {
  BenchSettings out;
  f.keys(s, {"modes", "hypotheses", "time_limit", "epsilon"}, where);
  out.modes.clear();
  out.hypotheses.clear();
  if (const json* modes = f.array(s, "modes", where)) {
    std::string list;
    for (const json& m : *modes) {
      if (!list.empty()) list += ',';
      list += m.is_string() ? m.get<std::string>() : m.dump();
    }
    auto parsedModes = parseModeList(list);
    if (!parsedModes.ok())
      f.fail(where, "modes", parsedModes.error().message);
    else
      out.modes = *parsedModes;
  }
  if (const json* hyps = f.array(s, "hypotheses", where)) {
    std::string list;
    for (const json& h : *hyps) {
      if (!list.empty()) list += ',';
      list += h.dump();
    }
    if (!hyps->empty()) {
      auto parsedHyps = parseHypothesisList(list);
      if (!parsedHyps.ok())
        f.fail(where, "hypotheses", parsedHyps.error().message);
      else
        out.hypotheses = *parsedHyps;
    }
  }
  out.timeLimit = f.num(s, "time_limit", where);
  out.epsilon = f.num(s, "epsilon", where);
  return out;
}

}  // namespace benchjson

using benchjson::parseRun;
using benchjson::parseSource;
using benchjson::runJson;
using benchjson::sourceJson;

std::string benchJson(const BenchResults& results) {
  ojson j;
  j["format"] = kBenchFormat;
  j["version"] = kBenchFormatVersion;
  j["dataset"] = {{"name", results.datasetName},
                  {"path", results.datasetPath},
                  {"problems", results.datasetProblems}};
  j["settings"] = benchjson::settingsJson(results.settings);
  j["timing_comparable"] = results.timingComparable();
  ojson& sources = j["sources"] = ojson::array();
  for (const RunEnvironment& e : results.sources) sources.push_back(sourceJson(e));
  ojson& runs = j["runs"] = ojson::array();
  for (const RunRecord& r : results.runs) runs.push_back(runJson(r));
  ojson& summary = j["summary"] = ojson::array();
  for (const GroupSummary& g : summarizeRuns(results.runs, results.settings)) {
    summary.push_back({{"mode", std::string(modeName(g.mode))},
                       {"hypotheses", g.hypotheses},
                       {"runs", g.runs},
                       {"solved", g.solved},
                       {"errors", g.errors},
                       {"success_rate",
                        g.runs ? ojson(static_cast<double>(g.solved) / static_cast<double>(g.runs))
                               : ojson(nullptr)},
                       {"time_limit_hits", g.timeLimitHits},
                       {"planning_time", sampleJson(g.planningTime)},
                       {"path_duration", sampleJson(g.pathDuration)},
                       {"expansions", sampleJson(g.expansions)},
                       {"reroutes", sampleJson(g.reroutes)}});
  }
  // File names and messages may hold bytes that are not UTF-8: replace them, never throw.
  return j.dump(1, ' ', false, ojson::error_handler_t::replace) + "\n";
}

Result<BenchResults> parseBenchJson(const std::string& text, const std::string& source) {
  auto parsed = jsonio::parseJson(text, source);
  if (!parsed.ok()) return parsed.error();
  const json& j = *parsed;
  if (auto r = jsonio::checkHeader(j, kBenchFormat, kBenchFormatVersion, source); !r.ok()) {
    return r.error();
  }
  try {
    FieldReader f(source);
    f.keys(j,
           {"format", "version", "dataset", "settings", "timing_comparable", "sources", "runs",
            "summary"},
           "");
    BenchResults out;
    if (const json* d = f.object(j, "dataset", "")) {
      f.keys(*d, {"name", "path", "problems"}, "dataset");
      out.datasetName = f.str(*d, "name", "dataset");
      out.datasetPath = f.str(*d, "path", "dataset");
      out.datasetProblems = f.count(*d, "problems", "dataset");
    }
    if (const json* s = f.object(j, "settings", "")) {
      out.settings = benchjson::parseSettings(f, *s, "settings");
    }
    if (const json* sources = f.array(j, "sources", "")) {
      for (std::size_t i = 0; i < sources->size() && !f.error(); ++i) {
        const std::string w = "sources[" + std::to_string(i) + "]";
        if (!(*sources)[i].is_object())
          f.fail("", w, "expected an object");
        else
          out.sources.push_back(parseSource(f, (*sources)[i], w));
      }
    }
    if (const json* runs = f.array(j, "runs", "")) {
      for (std::size_t i = 0; i < runs->size() && !f.error(); ++i) {
        const std::string w = "runs[" + std::to_string(i) + "]";
        if (!(*runs)[i].is_object())
          f.fail("", w, "expected an object");
        else
          out.runs.push_back(parseRun(f, (*runs)[i], w));
      }
    }
    if (f.error()) return *f.error();
    return out;
  } catch (const json::exception& e) {
    return makeError(ErrorKind::Invalid, source + ": " + e.what());
  }
}

Result<BenchResults> readBenchJson(const std::filesystem::path& file) {
  auto text = jsonio::readText(file, "benchmark results.json");
  if (!text.ok()) return text.error();
  return parseBenchJson(*text, file.string());
}

}  // namespace hyposcope
