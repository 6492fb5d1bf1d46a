// Text exports of a Trace: JSON Lines, one JSON document, the Chrome trace-event timeline and the
// summary printed by `hyposcope trace info`.
#include <algorithm>
#include <string>

#include "hyposcope/trace/trace_json.hpp"

namespace hyposcope {
namespace {

using nlohmann::json;

constexpr int kPid = 1;
// Counter samples are emitted at most this often (trace seconds), plus the final value.
constexpr double kCounterInterval = 0.0005;

double us(double seconds) { return seconds * 1e6; }
int tidOf(ContextId c) { return static_cast<int>(c) + 1; }  // tid 0 is special in some viewers

json contextJson(const TraceContext& c) {
  json j = {{"id", c.id},         {"begin", c.begin},       {"end", c.end},
            {"events", c.eventCount}, {"startTime", c.startTime}, {"endTime", c.endTime},
            {"finished", c.finished}, {"success", c.success}};
  j["hypothesis"] = c.hypothesis ? json(*c.hypothesis) : json(nullptr);
  j["parent"] = c.parent ? json(*c.parent) : json(nullptr);
  return j;
}

std::string contextName(const TraceContext& c) {
  if (c.id == 0) return "main search";
  std::string n = "reroute " + std::to_string(c.id);
  if (c.hypothesis) n += " (h" + std::to_string(*c.hypothesis) + ")";
  return n;
}

}  // namespace

void writeTraceJsonl(std::ostream& out, const Trace& trace, const TraceExportFilter& filter) {
  const auto& events = trace.events();
  const std::uint64_t end = std::min<std::uint64_t>(filter.to, events.size());
  for (std::uint64_t i = filter.from; i < end; ++i) {
    if (!filter.accepts(i, events[i])) continue;
    json j = eventToJson(events[i]);
    j["index"] = i;
    out << j.dump() << '\n';
  }
}

json traceToJson(const Trace& trace, const TraceExportFilter& filter) {
  json events = json::array();
  const std::uint64_t end = std::min<std::uint64_t>(filter.to, trace.size());
  for (std::uint64_t i = filter.from; i < end; ++i) {
    if (!filter.accepts(i, trace.events()[i])) continue;
    json j = eventToJson(trace.events()[i]);
    j["index"] = i;
    events.push_back(std::move(j));
  }
  return {{"format", "hyposcope-trace-json"},
          {"version", 1},
          {"traceFormatVersion", trace.origin().formatVersion},
          {"metadata", trace.metadata()},
          {"summary", traceSummaryJson(trace)},
          {"events", std::move(events)}};
}

json traceSummaryJson(const Trace& trace) {
  const TraceOrigin& o = trace.origin();
  json counts = json::object();
  for (std::size_t k = 0; k < kEventKindCount; ++k) counts[std::string(kEventKindNames[k])] = trace.count(static_cast<EventKind>(k));
  json contexts = json::array();
  for (const auto& c : trace.contexts()) contexts.push_back(contextJson(c));
  json bookmarks = json::array();
  for (const auto& b : o.bookmarks) bookmarks.push_back({{"name", b.name}, {"eventIndex", b.eventIndex}});
  const json& meta = trace.metadata();
  json problem = nullptr, mode = nullptr;
  if (meta.is_object() && meta.contains("problem") && meta["problem"].is_object() && meta["problem"].contains("name")) {
    problem = meta["problem"]["name"];
  }
  if (meta.is_object() && meta.contains("mode")) mode = meta["mode"];
  json solution = nullptr;
  if (const SolutionImproved* s = trace.finalSolution()) {
    solution = {{"cost", s->cost}, {"primaryDuration", s->primaryDuration}, {"epsilon", s->epsilon},
                {"pathLength", s->path.size()}, {"eventIndex", *trace.finalSolutionIndex()}};
  }
  json finish = nullptr;
  if (auto r = trace.finishReason()) finish = finishReasonName(*r);
  return {{"source", o.source},       {"formatVersion", o.formatVersion},   {"writer", o.writer},
          {"recovered", o.recovered}, {"recoveryMessage", o.recoveryMessage}, {"problem", problem},
          {"mode", mode},             {"events", trace.size()},              {"counts", counts},
          {"contexts", contexts},     {"duration", trace.duration()},        {"solution", solution},
          {"finishReason", finish},   {"bookmarks", bookmarks}};
}

json traceToChrome(const Trace& trace) {
  json out = json::array();
  const auto& events = trace.events();
  const json& meta = trace.metadata();
  std::string title = "hyposcope";
  if (meta.is_object() && meta.contains("problem") && meta["problem"].is_object() &&
      meta["problem"].contains("name") && meta["problem"]["name"].is_string()) {
    title += ": " + meta["problem"]["name"].get<std::string>();
  }
  out.push_back({{"ph", "M"}, {"name", "process_name"}, {"pid", kPid}, {"tid", 0}, {"args", {{"name", title}}}});
  for (const auto& c : trace.contexts()) {
    out.push_back({{"ph", "M"}, {"name", "thread_name"}, {"pid", kPid}, {"tid", tidOf(c.id)},
                   {"args", {{"name", contextName(c)}}}});
    out.push_back({{"ph", "M"}, {"name", "thread_sort_index"}, {"pid", kPid}, {"tid", tidOf(c.id)},
                   {"args", {{"sort_index", c.id}}}});
    if (c.id != 0) {
      json args = {{"events", c.eventCount}, {"success", c.success}, {"finished", c.finished}};
      if (c.hypothesis) args["hypothesis"] = *c.hypothesis;
      out.push_back({{"ph", "X"}, {"name", contextName(c)}, {"cat", "reroute"}, {"pid", kPid}, {"tid", tidOf(c.id)},
                     {"ts", us(c.startTime)}, {"dur", us(std::max(0.0, c.endTime - c.startTime))}, {"args", args}});
    }
  }

  // Spans of the search and of each ARA* iteration, closed by the next iteration or the finish.
  const double endTime = trace.duration();
  std::optional<std::size_t> openIteration, searchStart;
  auto closeIteration = [&](double t) {
    if (!openIteration) return;
    const Event& e = events[*openIteration];
    const auto& it = std::get<IterationStarted>(e.payload);
    out.push_back({{"ph", "X"}, {"name", "iteration " + std::to_string(it.iteration)}, {"cat", "ara"}, {"pid", kPid},
                   {"tid", tidOf(e.context)}, {"ts", us(e.time)}, {"dur", us(std::max(0.0, t - e.time))},
                   {"args", {{"epsilon", it.epsilon}}}});
    openIteration.reset();
  };
  auto instant = [&](const Event& e, std::string name, json args) {
    out.push_back({{"ph", "i"}, {"s", "t"}, {"name", std::move(name)}, {"cat", eventKindName(e.payload)},
                   {"pid", kPid}, {"tid", tidOf(e.context)}, {"ts", us(e.time)}, {"args", std::move(args)}});
  };
  std::uint64_t expanded = 0, openInserts = 0;
  double lastCounter = -1.0;
  auto counter = [&](double t) {
    out.push_back({{"ph", "C"}, {"name", "search"}, {"pid", kPid}, {"tid", 0}, {"ts", us(t)},
                   {"args", {{"expanded", expanded}, {"open_inserts", openInserts}}}});
    lastCounter = t;
  };

  for (std::size_t i = 0; i < events.size(); ++i) {
    const Event& e = events[i];
    bool counted = false;
    if (const auto* s = std::get_if<SearchStarted>(&e.payload)) {
      if (e.context == 0) searchStart = i;
      (void)s;
    } else if (std::holds_alternative<IterationStarted>(e.payload)) {
      closeIteration(e.time);
      openIteration = i;
    } else if (std::holds_alternative<NodeExpanded>(e.payload)) {
      ++expanded;
      counted = true;
    } else if (const auto* n = std::get_if<NodeCostImproved>(&e.payload)) {
      openInserts += n->inOpen ? 1 : 0;
      counted = true;
    } else if (const auto* g = std::get_if<GoalReached>(&e.payload)) {
      instant(e, "goal reached", {{"node", g->node}, {"g", g->g}});
    } else if (const auto* d = std::get_if<DivergenceFound>(&e.payload)) {
      instant(e, "divergence h" + std::to_string(d->hypothesis), {{"goalNode", d->goalNode}});
    } else if (const auto* u = std::get_if<GoalEdgeCostUpdated>(&e.payload)) {
      instant(e, "goal edge updated", {{"cost", u->cost}});
    } else if (const auto* r = std::get_if<GraphRevised>(&e.payload)) {
      instant(e, "graph revised", {{"removed", r->removed.size()}, {"divergenceNode", r->divergenceNode}});
    } else if (const auto* s2 = std::get_if<SolutionImproved>(&e.payload)) {
      instant(e, "solution", {{"cost", s2->cost}, {"epsilon", s2->epsilon}, {"pathLength", s2->path.size()}});
    } else if (const auto* f = std::get_if<SearchFinished>(&e.payload)) {
      if (e.context == 0) {
        closeIteration(e.time);
        instant(e, std::string("finished: ") + std::string(finishReasonName(f->reason)), {{"solved", f->solved}});
      }
    }
    if (counted && e.time - lastCounter >= kCounterInterval) counter(e.time);
  }
  closeIteration(endTime);
  if (expanded + openInserts > 0) counter(endTime);
  if (searchStart) {
    const Event& s = events[*searchStart];
    const auto& p = std::get<SearchStarted>(s.payload);
    out.push_back({{"ph", "X"}, {"name", std::string("search ") + std::string(modeName(p.mode))}, {"cat", "search"},
                   {"pid", kPid}, {"tid", tidOf(0)}, {"ts", us(s.time)}, {"dur", us(std::max(0.0, endTime - s.time))},
                   {"args", {{"hypotheses", p.hypotheses}, {"epsilon", p.epsilon}}}});
  }
  return {{"traceEvents", std::move(out)}, {"displayTimeUnit", "ms"}};
}

}  // namespace hyposcope
