// The multi-hypothesis search's options side by side on a dataset (default datasets/field221): the
// goal reroutes (backward search or forward sub-search), Graph Revision's marking, and the
// heuristic, each variant planned on the same problems back to back in a rotating order, with
// SH/VEH as references. Prints per variant the means (planning time, main and reroute expansions,
// reroutes, revisions, solved, time-limit hits) and the paired ratios against the first variant:
// planning time over every problem, path duration and search cost over problems both solved.
//
// Usage: bench_reroute [DATASET] [--hyps 2,3] [--time-limit S] [--every N] [--offset K]
//                      [--variants V1;V2;...] [--refs sh,veh]
// A variant is MODE[:option=value,...] with options reroute=backward|forward, revision=state|avoid,
// heuristic=union|mean.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "hyposcope/base/build_info.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/search/planner.hpp"

using namespace hyposcope;

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t end = s.find(sep, start);
    out.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

struct Variant {
  std::string label;
  Mode mode = Mode::GEGRH;
  PlannerParams overrides;  // only the fields the options name are taken from here
  bool setReroute = false;
  bool setRevision = false;
  bool setHeuristic = false;
};

// Parses "gegrh:reroute=forward"; returns false with a message on stderr when it cannot.
bool parseVariant(const std::string& text, Variant& v) {
  v.label = text;
  const auto parts = split(text, ':');
  auto mode = parseMode(parts[0]);
  if (!mode.ok()) {
    std::cerr << mode.error().message << "\n";
    return false;
  }
  v.mode = mode.value();
  if (parts.size() < 2) return true;
  for (const auto& kv : split(parts[1], ',')) {
    const auto eq = kv.find('=');
    const std::string key = kv.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : kv.substr(eq + 1);
    if (key == "reroute") {
      auto r = parseRerouteSearch(value);
      if (!r.ok()) {
        std::cerr << r.error().message << "\n";
        return false;
      }
      v.overrides.goalReroutes = r.value();
      v.setReroute = true;
    } else if (key == "revision") {
      auto r = parseRevisionScope(value);
      if (!r.ok()) {
        std::cerr << r.error().message << "\n";
        return false;
      }
      v.overrides.revisionScope = r.value();
      v.setRevision = true;
    } else if (key == "heuristic") {
      auto r = parseHypothesisHeuristic(value);
      if (!r.ok()) {
        std::cerr << r.error().message << "\n";
        return false;
      }
      v.overrides.hypothesisHeuristic = r.value();
      v.setHeuristic = true;
    } else {
      std::cerr << "unknown option '" << key << "' in variant " << text << "\n";
      return false;
    }
  }
  return true;
}

void apply(const Variant& v, PlannerParams& p) {
  if (v.setReroute) p.goalReroutes = v.overrides.goalReroutes;
  if (v.setRevision) p.revisionScope = v.overrides.revisionScope;
  if (v.setHeuristic) p.hypothesisHeuristic = v.overrides.hypothesisHeuristic;
}

struct Run {
  double planning = 0.0;
  bool solved = false;
  bool limited = false;
  double duration = 0.0;
  double cost = 0.0;
  SolveStats stats;
};

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  std::string dataset = std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/field221";
  std::vector<std::size_t> hypsList{2, 3};
  double timeLimit = 1.0;
  int every = 8, offset = 0;
  std::vector<std::string> variantTexts{"gegrh:reroute=forward,revision=state,heuristic=union", "gegrh"};
  std::vector<std::string> refs{"sh", "veh"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--help") {
      std::cout << "Usage: bench_reroute [DATASET] [--hyps 2,3] [--time-limit S] [--every N] [--offset K]\n"
                   "                     [--variants V1;V2;...] [--refs sh,veh]\n"
                   "Plans every N-th problem (from index K) of DATASET (default datasets/field221, N = 8)\n"
                   "in each variant MODE[:reroute=backward|forward,revision=state|avoid,heuristic=union|mean],\n"
                   "back to back in a rotating order, and\n"
                   "prints means and paired ratios against the first variant. --refs: modes planned once\n"
                   "per problem with the problem's own options, for reference (empty: none).\n";
      return 0;
    } else if (a == "--hyps") {
      hypsList.clear();
      for (const auto& s : split(next(), ',')) hypsList.push_back(std::stoul(s));
    } else if (a == "--time-limit") {
      timeLimit = std::stod(next());
    } else if (a == "--every") {
      every = std::max(1, std::stoi(next()));
    } else if (a == "--offset") {
      offset = std::max(0, std::stoi(next()));
    } else if (a == "--variants") {
      variantTexts = split(next(), ';');
    } else if (a == "--refs") {
      const std::string r = next();
      refs = r.empty() ? std::vector<std::string>{} : split(r, ',');
    } else if (a.rfind("--", 0) != 0) {
      dataset = a;
    } else {
      std::cerr << "unknown option " << a << " (see --help)\n";
      return 2;
    }
  }
  std::vector<Variant> variants;
  for (const auto& r : refs) {
    Variant v;
    if (!parseVariant(r, v)) return 2;
    variants.push_back(v);
  }
  const std::size_t firstCompared = variants.size();
  for (const auto& t : variantTexts) {
    Variant v;
    if (!parseVariant(t, v)) return 2;
    variants.push_back(v);
  }
  auto index = readDatasetIndex(dataset);
  if (!index.ok()) {
    std::cerr << index.error().message << "\n";
    return 1;
  }
  std::vector<Problem> problems;
  for (std::size_t i = static_cast<std::size_t>(offset); i < index->problems.size(); i += static_cast<std::size_t>(every)) {
    auto p = readProblem(index->problems[i]);
    if (!p.ok()) {
      std::cerr << "skipping " << index->problems[i] << ": " << p.error().message << "\n";
      continue;
    }
    problems.push_back(std::move(p.value()));
  }
  std::printf("%s\ndataset %s: %zu problems (every %d-th from %d), time limit %.2f s\n", buildInfoString().c_str(),
              dataset.c_str(), problems.size(), every, offset, timeLimit);
  for (std::size_t hyps : hypsList) {
    // runs[variant][problem]
    std::vector<std::vector<Run>> runs(variants.size(), std::vector<Run>(problems.size()));
    for (std::size_t pi = 0; pi < problems.size(); ++pi) {
      for (std::size_t k = 0; k < variants.size(); ++k) {
        const std::size_t vi = (k + pi) % variants.size();
        const Variant& v = variants[vi];
        Problem p = problems[pi];
        p.world = problems[pi].world.newest(v.mode == Mode::SH ? 1 : hyps);
        p.planner.timeLimit = timeLimit;
        apply(v, p.planner);
        const SolveResult r = makePlanner(v.mode)->solve(p, StopCondition::after(timeLimit), nullptr);
        Run& run = runs[vi][pi];
        run.planning = r.stats.planningTime;
        run.solved = hasSolution(r.status);
        run.limited = r.status == SolveStatus::TimeLimitWithSolution || r.status == SolveStatus::TimeLimitNoSolution;
        run.duration = r.pathDuration;
        run.cost = r.searchCost;
        run.stats = r.stats;
      }
      std::fprintf(stderr, ".");
    }
    std::fprintf(stderr, "\n");
    std::printf("\n%zu hypotheses\n%-34s %8s %8s %9s %9s %7s %6s %7s %5s | %-9s %-9s %-9s %5s\n", hyps, "variant",
                "plan(s)", "med(s)", "exp", "rr_exp", "rr", "fail", "revis", "lim", "plan/ref", "path/ref", "cost/ref",
                "both");
    for (std::size_t vi = 0; vi < variants.size(); ++vi) {
      std::vector<double> plan, exp, rexp, rr, fail, rev;
      int solved = 0, limited = 0;
      for (const Run& r : runs[vi]) {
        plan.push_back(r.planning);
        exp.push_back(static_cast<double>(r.stats.expansions));
        rexp.push_back(static_cast<double>(r.stats.rerouteExpansions));
        rr.push_back(static_cast<double>(r.stats.reroutes));
        fail.push_back(static_cast<double>(r.stats.failedReroutes));
        rev.push_back(static_cast<double>(r.stats.revisions));
        solved += r.solved;
        limited += r.limited;
      }
      std::printf("%-34s %8.3f %8.3f %9.0f %9.0f %7.1f %6.1f %7.2f %5d", variants[vi].label.c_str(), mean(plan),
                  median(plan), mean(exp), mean(rexp), mean(rr), mean(fail), mean(rev), limited);
      const std::size_t ref = firstCompared < variants.size() ? firstCompared : 0;
      if (vi != ref) {
        double planA = 0, planB = 0, durA = 0, durB = 0, costA = 0, costB = 0;
        int both = 0;
        for (std::size_t pi = 0; pi < problems.size(); ++pi) {
          planA += runs[vi][pi].planning;
          planB += runs[ref][pi].planning;
          if (runs[vi][pi].solved && runs[ref][pi].solved) {
            ++both;
            durA += runs[vi][pi].duration;
            durB += runs[ref][pi].duration;
            costA += runs[vi][pi].cost;
            costB += runs[ref][pi].cost;
          }
        }
        std::printf(" | %9.3f %9.3f %9.3f %5d", planB > 0 ? planA / planB : 0.0, durB > 0 ? durA / durB : 0.0,
                    costB > 0 ? costA / costB : 0.0, both);
      }
      std::printf("   solved %d/%zu\n", solved, problems.size());
    }
    // Problem by problem, the first compared variant against each other one: the largest revision counts.
    std::printf("most revisions (%s): ", variants[firstCompared < variants.size() ? firstCompared : 0].label.c_str());
    std::vector<std::pair<std::uint64_t, std::size_t>> order;
    for (std::size_t pi = 0; pi < problems.size(); ++pi) {
      order.push_back({runs[firstCompared < variants.size() ? firstCompared : 0][pi].stats.revisions, pi});
    }
    std::sort(order.rbegin(), order.rend());
    for (std::size_t i = 0; i < std::min<std::size_t>(5, order.size()); ++i) {
      std::printf("%s %llu", problems[order[i].second].name.c_str(), static_cast<unsigned long long>(order[i].first));
      for (std::size_t vi = firstCompared + 1; vi < variants.size(); ++vi) {
        std::printf("/%llu", static_cast<unsigned long long>(runs[vi][order[i].second].stats.revisions));
      }
      std::printf("; ");
    }
    std::printf("\n");
  }
  std::printf("\ncolumns: means per problem; med = median planning time; rr = reroutes (fail = failed); revis =\n"
              "graph revisions; lim = runs stopped by the time limit; X/ref = ratio of sums against the first\n"
              "compared variant (plan over every problem, path duration and search cost over problems both solved)\n");
  return 0;
}
