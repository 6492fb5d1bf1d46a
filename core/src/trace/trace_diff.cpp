// Diff of two traces of the same problem, and the JSON views of replay states and diffs.
#include <cmath>
#include <unordered_set>

#include "hyposcope/trace/replay.hpp"

namespace hyposcope {

namespace {

using nlohmann::json;

json stateJson(const LatticeState& s) { return {{"x", s.x}, {"y", s.y}, {"heading", s.heading}, {"speed", s.speed}}; }

json number(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  return v;
}

json nodeId(NodeId n) { return n == kNoNode ? json(nullptr) : json(n); }

// What must agree for two traces to be of the same problem: start, goal and map contents.
json problemKey(const Trace& t) {
  const json& m = t.metadata();
  json key = json::object();
  if (m.contains("problem") && m["problem"].is_object()) {
    key["start"] = m["problem"].value("start", json());
    key["goal"] = m["problem"].value("goal", json());
  }
  json hashes = json::array();
  if (m.contains("maps") && m["maps"].is_array()) {
    for (const auto& map : m["maps"]) hashes.push_back(map.value("hash", json()));
  }
  key["maps"] = hashes;
  return key;
}

struct Expansions {
  std::vector<LatticeState> states;      // in expansion order
  std::vector<std::uint64_t> events;     // event index of each
};

}  // namespace

// The Replay's tables are the simplest way to know every node's state; the diff needs no
// keyframes, so it builds its replays with one.
Result<TraceDiff> diffTraces(const Trace& a, const Trace& b, std::size_t sampleLimit) {
  const json ka = problemKey(a);
  const json kb = problemKey(b);
  if (ka != kb) {
    return makeError(ErrorKind::Invalid, "the traces are not of the same problem: " + ka.dump() + " vs " + kb.dump());
  }
  ReplayOptions options;
  options.keyframeInterval = std::numeric_limits<std::uint64_t>::max();
  Replay ra(a, options);
  Replay rb(b, options);
  // Reach the tables through a state at the last event.
  auto expansionsOf = [](const Trace& t, const Replay& r) -> Expansions {
    Expansions x;
    if (t.size() == 0) return x;
    auto s = r.stateAt(t.size() - 1);
    if (!s) return x;
    for (std::uint64_t i = 0; i < t.size(); ++i) {
      const Event& e = t.events()[i];
      if (e.context != 0) continue;
      if (const auto* ne = std::get_if<NodeExpanded>(&e.payload)) {
        x.states.push_back(s->node(ne->node).state);
        x.events.push_back(i);
      }
    }
    return x;
  };
  const Expansions xa = expansionsOf(a, ra);
  const Expansions xb = expansionsOf(b, rb);

  TraceDiff diff;
  auto fill = [&](TraceDiffSide& side, const Trace& t, const Expansions& mine, const Expansions& other) {
    side.mode = t.metadata().value("mode", std::string());
    if (t.size() > 0) {  // the search's own record of its mode wins over the metadata's
      if (const auto* st = std::get_if<SearchStarted>(&t.at(0).payload)) side.mode = modeName(st->mode);
    }
    side.expansions = mine.states.size();
    std::unordered_set<LatticeState, LatticeStateHash> theirs(other.states.begin(), other.states.end());
    std::unordered_set<LatticeState, LatticeStateHash> seen;
    for (const LatticeState& s : mine.states) {
      if (!seen.insert(s).second) continue;
      if (!theirs.count(s)) {
        ++side.onlyHere;
        if (side.onlyHereSample.size() < sampleLimit) side.onlyHereSample.push_back(s);
      }
    }
    side.distinctExpanded = seen.size();
    if (const SolutionImproved* sol = t.finalSolution()) side.solution = *sol;
    side.finish = t.finishReason();
    if (const SearchFinished* f = t.searchFinished()) side.planningTime = f->planningTime;
  };
  fill(diff.a, a, xa, xb);
  fill(diff.b, b, xb, xa);
  diff.commonExpanded = diff.a.distinctExpanded - diff.a.onlyHere;

  const std::size_t n = std::min(xa.states.size(), xb.states.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!(xa.states[i] == xb.states[i])) {
      diff.firstDivergingExpansion = i;
      diff.firstDivergingEventA = xa.events[i];
      diff.firstDivergingEventB = xb.events[i];
      break;
    }
  }
  if (!diff.firstDivergingExpansion && xa.states.size() != xb.states.size()) {
    diff.firstDivergingExpansion = n;
    if (n < xa.states.size()) diff.firstDivergingEventA = xa.events[n];
    if (n < xb.states.size()) diff.firstDivergingEventB = xb.events[n];
  }

  auto solutionStates = [](const Trace& t, const Replay& r, TraceDiffSide& side) {
    if (!t.finalSolutionIndex() || !side.solution) return;
    auto s = r.stateAt(*t.finalSolutionIndex());
    if (!s) return;
    for (NodeId id : side.solution->path) side.solutionStates.push_back(s->node(id).state);
  };
  solutionStates(a, ra, diff.a);
  solutionStates(b, rb, diff.b);
  diff.sameSolutionPath = diff.a.solution && diff.b.solution && diff.a.solutionStates == diff.b.solutionStates;
  return diff;
}

json replayNodeToJson(const ReplayNode& n) {
  json j = {{"id", n.id},
            {"status", replayStatusName(n.status)},
            {"g", number(n.g)},
            {"h", number(n.h)},
            {"f", number(n.f)},
            {"parent", nodeId(n.parent)}};
  j["state"] = n.stateKnown ? stateJson(n.state) : json(nullptr);
  if (n.parent != kNoNode) j["primitive"] = n.primitive;
  if (n.candidate) j["candidate"] = true;
  if (n.expanded) j["expanded"] = true;
  j["createdAt"] = n.createdAt;
  return j;
}

json stateToJson(const TraceState& s, const StateJsonOptions& options) {
  json j = {{"step", s.step()},
            {"event", eventKindName(s.event().payload)},
            {"mode", modeName(s.mode())},
            {"hypotheses", s.hypothesisCount()},
            {"epsilon", s.epsilon()},
            {"iteration", s.iteration()},
            {"contextStack", s.contextStack()}};
  json contexts = json::array();
  for (ContextId c : s.contextStack()) {
    json cj = {{"id", c}, {"nodes", s.nodeCount(c)}};
    const auto counts = s.statusCounts(c);
    json cs = json::object();
    for (std::size_t k = 0; k < kReplayStatusCount; ++k) cs[std::string(replayStatusName(static_cast<ReplayStatus>(k)))] = counts[k];
    cj["statusCounts"] = cs;
    cj["openSize"] = counts[static_cast<std::size_t>(ReplayStatus::Open)];
    json open = json::array();
    for (NodeId id : s.openList(c, options.openLimit)) open.push_back(replayNodeToJson(s.node(id, c)));
    cj["open"] = open;
    if (options.allNodes) {
      json nodes = json::array();
      for (NodeId id = 0; id < s.nodeCount(c); ++id) nodes.push_back(replayNodeToJson(s.node(id, c)));
      cj["allNodes"] = nodes;
    }
    contexts.push_back(cj);
  }
  j["contexts"] = contexts;
  if (const SolutionImproved* sol = s.bestSolution()) {
    j["bestSolution"] = {{"event", *s.bestSolutionEvent()},
                         {"cost", number(sol->cost)},
                         {"primaryDuration", number(sol->primaryDuration)},
                         {"epsilon", sol->epsilon},
                         {"path", sol->path}};
  } else {
    j["bestSolution"] = nullptr;
  }
  json hyps = json::array();
  for (const HypothesisState& h : s.hypotheses()) {
    json hj = {{"hypothesis", h.hypothesis}, {"evaluated", h.evaluated}};
    if (h.evaluated) {
      hj["goalNode"] = nodeId(h.goalNode);
      hj["divergenceNode"] = nodeId(h.divergenceNode);
      hj["rerouteFrom"] = nodeId(h.rerouteFrom);
      hj["rerouteStarted"] = h.rerouteStarted ? json(*h.rerouteStarted) : json(nullptr);
      hj["rerouteFinished"] = h.rerouteFinished ? json(*h.rerouteFinished) : json(nullptr);
      hj["rerouteSucceeded"] = h.rerouteSucceeded;
      hj["cost"] = h.cost ? number(*h.cost) : json(nullptr);
      // The hypothesis's path as data: main-search nodes, then the reroute's world poses.
      if (const auto path = s.hypothesisPath(h)) {
        json prefix = json::array(), states = json::array(), reroute = json::array();
        for (NodeId n : path->prefix) {
          prefix.push_back(n);
          const ReplayNode node = s.node(n);
          states.push_back(node.stateKnown ? stateJson(node.state) : json(nullptr));
        }
        for (const auto& q : path->reroute) reroute.push_back({q.x, q.y, q.heading, q.speed});
        hj["path"] = {{"prefix", prefix},
                      {"prefixStates", states},
                      {"reroute", reroute},
                      {"rerouted", path->rerouted},
                      {"failed", path->failed}};
      }
    }
    hyps.push_back(hj);
  }
  j["hypothesisStates"] = hyps;
  return j;
}

json diffToJson(const TraceDiff& d) {
  auto side = [](const TraceDiffSide& s) {
    json j = {{"mode", s.mode},
              {"expansions", s.expansions},
              {"distinctExpanded", s.distinctExpanded},
              {"onlyHere", s.onlyHere},
              {"planningTime", s.planningTime}};
    json sample = json::array();
    for (const auto& st : s.onlyHereSample) sample.push_back(stateJson(st));
    j["onlyHereSample"] = sample;
    j["finish"] = s.finish ? json(std::string(finishReasonName(*s.finish))) : json(nullptr);
    if (s.solution) {
      json path = json::array();
      for (const auto& st : s.solutionStates) path.push_back(stateJson(st));
      j["solution"] = {{"cost", number(s.solution->cost)},
                       {"primaryDuration", number(s.solution->primaryDuration)},
                       {"epsilon", s.solution->epsilon},
                       {"path", path}};
    } else {
      j["solution"] = nullptr;
    }
    return j;
  };
  auto opt = [](const std::optional<std::uint64_t>& v) { return v ? json(*v) : json(nullptr); };
  return {{"a", side(d.a)},
          {"b", side(d.b)},
          {"commonExpanded", d.commonExpanded},
          {"firstDivergingExpansion", opt(d.firstDivergingExpansion)},
          {"firstDivergingEventA", opt(d.firstDivergingEventA)},
          {"firstDivergingEventB", opt(d.firstDivergingEventB)},
          {"sameSolutionPath", d.sameSolutionPath}};
}

}  // namespace hyposcope
