// The summary table (per mode and hypothesis count) and the merge of sharded results.
#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "hyposcope/bench/benchmark.hpp"

namespace hyposcope {
namespace {

std::size_t modeOrder(Mode m, const BenchSettings& settings) {
  const auto it = std::find(settings.modes.begin(), settings.modes.end(), m);
  return static_cast<std::size_t>(it - settings.modes.begin());
}

std::string settingsDiff(const BenchSettings& a, const BenchSettings& b) {
  if (a.modes != b.modes) return "modes";
  if (a.hypotheses != b.hypotheses) return "hypotheses";
  if (a.timeLimit != b.timeLimit) return "time limit";
  if (a.epsilon != b.epsilon) return "epsilon";
  return "";
}

std::string listIndices(const std::vector<std::size_t>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size() && i < 10; ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  if (v.size() > 10) s += ", ... (" + std::to_string(v.size()) + " in all)";
  return s;
}

}  // namespace

void sortRuns(std::vector<RunRecord>& runs, const BenchSettings& settings) {
  std::stable_sort(runs.begin(), runs.end(), [&](const RunRecord& a, const RunRecord& b) {
    if (a.problemIndex != b.problemIndex) return a.problemIndex < b.problemIndex;
    const auto ma = modeOrder(a.mode, settings);
    const auto mb = modeOrder(b.mode, settings);
    if (ma != mb) return ma < mb;
    return a.hypotheses < b.hypotheses;
  });
}

std::vector<GroupSummary> summarizeRuns(const std::vector<RunRecord>& runs,
                                        const BenchSettings& settings) {
  std::vector<GroupSummary> groups;
  auto add = [&](Mode m, int h) {
    GroupSummary g;
    g.mode = m;
    g.hypotheses = h;
    groups.push_back(std::move(g));
  };
  if (std::find(settings.modes.begin(), settings.modes.end(), Mode::SH) != settings.modes.end()) {
    add(Mode::SH, 1);
  }
  for (int h : settings.hypotheses) {
    for (Mode m : settings.modes) {
      if (m != Mode::SH) add(m, h);
    }
  }
  for (GroupSummary& g : groups) {
    std::vector<double> expansions;
    std::vector<double> reroutes;
    for (const RunRecord& r : runs) {
      if (r.mode != g.mode || r.hypotheses != g.hypotheses) continue;
      ++g.runs;
      if (r.status == "error") {
        ++g.errors;
        continue;
      }
      if (r.timeLimitHit) ++g.timeLimitHits;
      g.planningTimes.push_back(r.planningTime);
      expansions.push_back(static_cast<double>(r.expansions));
      reroutes.push_back(static_cast<double>(r.reroutes));
      if (r.solved) {
        ++g.solved;
        g.pathDurations.push_back(r.pathDuration);
      }
    }
    g.planningTime = summarize(g.planningTimes);
    g.pathDuration = summarize(g.pathDurations);
    g.expansions = summarize(expansions);
    g.reroutes = summarize(reroutes);
  }
  return groups;
}

Result<BenchResults> mergeResults(const std::vector<BenchResults>& parts) {
  if (parts.empty()) return makeError(ErrorKind::Invalid, "merge: no results to merge");
  BenchResults out;
  const BenchResults& first = parts.front();
  out.datasetName = first.datasetName;
  out.datasetPath = first.datasetPath;
  out.datasetProblems = first.datasetProblems;
  out.settings = first.settings;
  using Key = std::tuple<std::size_t, Mode, int>;
  std::set<Key> seen;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const BenchResults& p = parts[k];
    const std::string which = "merge: input " + std::to_string(k + 1);
    if (p.datasetName != first.datasetName || p.datasetProblems != first.datasetProblems) {
      return makeError(ErrorKind::Invalid, which + " is of dataset '" + p.datasetName + "' (" +
                                               std::to_string(p.datasetProblems) +
                                               " problems), the first of '" + first.datasetName +
                                               "' (" + std::to_string(first.datasetProblems) + ")");
    }
    if (const std::string d = settingsDiff(p.settings, first.settings); !d.empty()) {
      return makeError(ErrorKind::Invalid, which + " was run with other " + d + " than the first");
    }
    for (const RunEnvironment& s : p.sources) out.sources.push_back(s);
    for (const RunRecord& r : p.runs) {
      if (r.problemIndex >= out.datasetProblems) {
        return makeError(ErrorKind::Invalid, which + ": problem index " +
                                                 std::to_string(r.problemIndex) +
                                                 " is outside the dataset");
      }
      const auto counts = hypothesisCountsFor(r.mode, out.settings);
      if (modeOrder(r.mode, out.settings) == out.settings.modes.size() ||
          std::find(counts.begin(), counts.end(), r.hypotheses) == counts.end()) {
        return makeError(ErrorKind::Invalid, which + ": a run in " + std::string(modeName(r.mode)) +
                                                 " with " + std::to_string(r.hypotheses) +
                                                 " hypotheses is not in its settings");
      }
      if (!seen.insert({r.problemIndex, r.mode, r.hypotheses}).second) {
        return makeError(ErrorKind::Invalid,
                         which + ": problem " + r.problem + " in " + std::string(modeName(r.mode)) +
                             " with " + std::to_string(r.hypotheses) +
                             " hypotheses is already in an earlier input (a shard given twice?)");
      }
      out.runs.push_back(r);
    }
  }
  // Every problem must have all of its runs: a missing shard would silently shrink the table.
  std::map<std::size_t, std::size_t> perProblem;
  for (const RunRecord& r : out.runs) ++perProblem[r.problemIndex];
  std::size_t expected = 0;
  for (Mode m : out.settings.modes) expected += hypothesisCountsFor(m, out.settings).size();
  std::vector<std::size_t> missing;
  for (std::size_t i = 0; i < out.datasetProblems; ++i) {
    if (perProblem[i] != expected) missing.push_back(i);
  }
  if (!missing.empty()) {
    return makeError(ErrorKind::Invalid, "merge: problems " + listIndices(missing) + " (of " +
                                             std::to_string(out.datasetProblems) +
                                             ") are missing runs: is a shard missing?");
  }
  sortRuns(out.runs, out.settings);
  // Stable: the sessions of a resumed shard keep their order.
  std::stable_sort(out.sources.begin(), out.sources.end(),
                   [](const RunEnvironment& a, const RunEnvironment& b) {
                     return a.shard.index < b.shard.index;
                   });
  return out;
}

}  // namespace hyposcope
