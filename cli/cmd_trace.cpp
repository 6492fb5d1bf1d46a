// hyposcope trace: inspect and export trace files. A thin front end over the Trace model.
//   trace info FILE [--json]
//   trace export FILE --format jsonl|json|chrome [--from K] [--to K] [--kinds a,b] [-o OUT]
//   trace bookmark FILE NAME STEP
//   trace bookmarks FILE
//   trace state FILE --step K|--last|--bookmark NAME [--json] [--open N] [--nodes]
//   trace diff A B [--json]
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "hyposcope/session/debug_session.hpp"
#include "hyposcope/trace/replay.hpp"
#include "hyposcope/trace/trace.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_json.hpp"

namespace hyposcope::cli {
namespace {

constexpr const char* kTraceHelp =
    "Usage: hyposcope trace <subcommand> [options]\n\n"
    "Subcommands:\n"
    "  info FILE [--json]          format version, writer, problem, counts per kind, contexts,\n"
    "                              duration, solution, and whether the file was recovered\n"
    "  export FILE --format F      write events as jsonl, json or chrome (Perfetto timeline)\n"
    "  bookmark FILE NAME STEP     append a named bookmark at event index STEP\n"
    "  bookmarks FILE              list the bookmarks\n"
    "  state FILE --step K         the search state after event K (replayed from keyframes)\n"
    "  diff A B                    what two traces of the same problem did differently\n\n"
    "Run 'hyposcope trace <subcommand> --help' for its options.\n";

constexpr const char* kInfoHelp =
    "Usage: hyposcope trace info FILE [--json]\n\n"
    "Prints what the trace holds. --json prints the same as one JSON object.\n"
    "Exit codes: 0 ok, 1 unreadable or damaged file, 2 bad arguments.\n";

constexpr const char* kExportHelp =
    "Usage: hyposcope trace export FILE --format jsonl|json|chrome [--from K] [--to K]\n"
    "                              [--kinds a,b,...] [-o OUT | --out OUT]\n\n"
    "  --format jsonl    one event per line (with its index)\n"
    "  --format json     one document: metadata, summary and events\n"
    "  --format chrome   Chrome trace-event JSON: open it in ui.perfetto.dev or chrome://tracing;\n"
    "                    one track per search context (--from/--to/--kinds do not apply)\n"
    "  --from K          first event index to include (default 0)\n"
    "  --to K            event index to stop before (default: the end)\n"
    "  --kinds a,b       only these kinds, e.g. node_expanded,solution_improved\n"
    "  -o, --out OUT     write to OUT instead of stdout\n";

constexpr const char* kBookmarkHelp =
    "Usage: hyposcope trace bookmark FILE NAME STEP\n\n"
    "Appends a bookmark NAME at event index STEP without rewriting the events. An existing\n"
    "bookmark with the same name moves.\n";

constexpr const char* kBookmarksHelp = "Usage: hyposcope trace bookmarks FILE\n\nLists the bookmarks: index and name.\n";

constexpr const char* kStateHelp =
    "Usage: hyposcope trace state FILE (--step K | --last | --bookmark NAME) [--json] [--open N] [--nodes]\n\n"
    "Replays the search to the state after event K: epsilon, ARA* iteration, the active search\n"
    "contexts (main search, reroutes), node counts per status, the open list in pop order, the best\n"
    "solution so far and each hypothesis's latest goal evaluation.\n\n"
    "  --step K          event index (0-based)\n"
    "  --last            the last event\n"
    "  --bookmark NAME   the event a bookmark names\n"
    "  --json            print one JSON object (fields: docs/trace_format.md, \"Replay\")\n"
    "  --open N          open-list entries to show per context (default 10 as text, 50 as JSON; 0 = all)\n"
    "  --nodes           with --json: every node of every active context\n"
    "Exit codes: 0 ok, 1 unreadable file or step beyond the trace, 2 bad arguments.\n";

constexpr const char* kDiffHelp =
    "Usage: hyposcope trace diff A B [--json]\n\n"
    "Compares two traces of the same problem (for example SH against GEGRH): expansions of each,\n"
    "lattice states expanded by one and not the other, the first expansion where they differ, and\n"
    "the two final solutions. Traces of different problems (start, goal or map contents) are refused.\n";

int fail(const std::string& sub, const Error& e) {
  std::cerr << "hyposcope trace " << sub << ": " << e.describe() << "\n";
  return 1;
}

std::string pad(std::string s, std::size_t w) {
  if (s.size() < w) s += std::string(w - s.size(), ' ');
  return s;
}

void printInfo(const Trace& t) {
  const nlohmann::json s = traceSummaryJson(t);
  std::cout << "file:            " << t.origin().source << "\n"
            << "format version:  " << t.origin().formatVersion << "\n"
            << "writer:          " << t.origin().writer << "\n";
  if (t.origin().recovered) {
    std::cout << "recovered:       yes (" << t.origin().recoveryMessage << ")\n";
  } else {
    std::cout << "recovered:       no (footer index intact)\n";
  }
  std::cout << "problem:         " << (s["problem"].is_string() ? s["problem"].get<std::string>() : "-") << "\n"
            << "mode:            " << (s["mode"].is_string() ? s["mode"].get<std::string>() : "-") << "\n"
            << "events:          " << t.size() << "\n"
            << "duration:        " << std::fixed << std::setprecision(6) << t.duration() << " s\n";
  if (const SolutionImproved* sol = t.finalSolution()) {
    std::cout << "solution:        cost " << sol->cost << ", primary duration " << sol->primaryDuration
              << " s, epsilon " << sol->epsilon << ", " << sol->path.size() << " nodes (event "
              << *t.finalSolutionIndex() << ")\n";
  } else {
    std::cout << "solution:        none\n";
  }
  const auto reason = t.finishReason();
  std::cout << "finish reason:   " << (reason ? std::string(finishReasonName(*reason)) : std::string("-")) << "\n";
  std::cout << "counts:\n";
  for (std::size_t k = 0; k < kEventKindCount; ++k) {
    std::cout << "  " << pad(std::string(kEventKindNames[k]), 24) << t.count(static_cast<EventKind>(k)) << "\n";
  }
  std::cout << "contexts:        " << t.contexts().size() << "\n";
  for (const auto& c : t.contexts()) {
    std::string hypothesis = "  ";
    if (c.hypothesis) hypothesis = std::string(1, 'h').append(std::to_string(*c.hypothesis));
    std::cout << "  " << pad(c.id == 0 ? "0 main" : std::to_string(c.id) + " reroute", 12) << hypothesis
              << "  events [" << c.begin
              << ", " << c.end << ") own " << c.eventCount << ", " << std::setprecision(6) << c.startTime << " .. "
              << c.endTime << " s" << (c.id == 0 ? "" : (c.finished ? (c.success ? ", success" : ", failed") : ", unfinished"))
              << "\n";
  }
  if (!t.origin().bookmarks.empty()) {
    std::cout << "bookmarks:\n";
    for (const auto& b : t.origin().bookmarks) std::cout << "  " << b.eventIndex << "  " << b.name << "\n";
  }
}

int runInfo(const Argv& argv) {
  Args a(argv, {}, {"json"});
  if (a.help()) {
    std::cout << kInfoHelp;
    return 0;
  }
  if (!a.ok()) return usageError("trace info", a.error());
  if (a.positional().size() != 1) return usageError("trace info", "expected one FILE");
  auto trace = Trace::load(a.positional()[0]);
  if (!trace) return fail("info", trace.error());
  if (a.has("json")) {
    std::cout << traceSummaryJson(*trace).dump(2) << "\n";
  } else {
    printInfo(*trace);
  }
  return 0;
}

int runExport(const Argv& argv) {
  Argv args = argv;
  for (auto& s : args) {
    if (s == "-o") s = "--out";
  }
  Args a(args, {"format", "from", "to", "kinds", "out"}, {});
  if (a.help()) {
    std::cout << kExportHelp;
    return 0;
  }
  if (!a.ok()) return usageError("trace export", a.error());
  if (a.positional().size() != 1) return usageError("trace export", "expected one FILE");
  const std::string format = a.get("format").value_or("");
  if (format != "jsonl" && format != "json" && format != "chrome") {
    return usageError("trace export", "--format must be jsonl, json or chrome");
  }
  TraceExportFilter filter;
  const auto from = a.integer("from");
  const auto to = a.integer("to");
  if (!a.ok()) return usageError("trace export", a.error());
  if ((from && *from < 0) || (to && *to < 0)) return usageError("trace export", "--from and --to must be >= 0");
  if (from) filter.from = static_cast<std::uint64_t>(*from);
  if (to) filter.to = static_cast<std::uint64_t>(*to);
  if (filter.from > filter.to) {
    return usageError("trace export", "--from " + std::to_string(filter.from) + " is after --to " +
                                          std::to_string(filter.to));
  }
  if (auto kinds = a.get("kinds")) {
    auto parsed = parseEventKinds(*kinds);
    if (!parsed) return usageError("trace export", "--kinds: " + parsed.error().message);
    filter.kinds = *parsed;
  }
  auto trace = Trace::load(a.positional()[0]);
  if (!trace) return fail("export", trace.error());
  if (trace->origin().recovered) std::cerr << "hyposcope trace export: note: " << trace->origin().recoveryMessage << "\n";

  std::ofstream file;
  std::ostream* out = &std::cout;
  if (auto path = a.get("out")) {
    file.open(*path, std::ios::binary | std::ios::trunc);
    if (!file) return fail("export", makeError(ErrorKind::Io, "cannot write '" + *path + "'"));
    out = &file;
  }
  if (format == "jsonl") {
    writeTraceJsonl(*out, *trace, filter);
  } else if (format == "json") {
    *out << traceToJson(*trace, filter).dump() << "\n";
  } else {
    *out << traceToChrome(*trace).dump() << "\n";
  }
  out->flush();
  if (!*out) return fail("export", makeError(ErrorKind::Io, "writing the output failed"));
  return 0;
}

int runBookmark(const Argv& argv) {
  Args a(argv, {}, {});
  if (a.help()) {
    std::cout << kBookmarkHelp;
    return 0;
  }
  if (!a.ok()) return usageError("trace bookmark", a.error());
  if (a.positional().size() != 3) return usageError("trace bookmark", "expected FILE NAME STEP");
  const std::string& step = a.positional()[2];
  std::size_t used = 0;
  unsigned long long index = 0;
  try {
    index = std::stoull(step, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != step.size() || step.empty() || step[0] == '-') {
    return usageError("trace bookmark", "STEP must be an event index, got '" + step + "'");
  }
  auto session = DebugSession::openFile(a.positional()[0], {.problem = std::nullopt, .follow = false, .findProblem = false});
  if (!session) return fail("bookmark", session.error());
  if (auto r = session->setBookmark(a.positional()[1], index); !r) return fail("bookmark", r.error());
  return 0;
}

int runBookmarks(const Argv& argv) {
  Args a(argv, {}, {});
  if (a.help()) {
    std::cout << kBookmarksHelp;
    return 0;
  }
  if (!a.ok()) return usageError("trace bookmarks", a.error());
  if (a.positional().size() != 1) return usageError("trace bookmarks", "expected one FILE");
  auto file = TraceFile::open(a.positional()[0]);  // the index alone: no events read
  if (!file) return fail("bookmarks", file.error());
  for (const auto& b : file->bookmarks()) std::cout << b.eventIndex << "\t" << b.name << "\n";
  return 0;
}

std::string num(double v) {
  std::ostringstream os;
  os << std::setprecision(6) << v;
  return os.str();
}

int runState(const Argv& argv) {
  Args a(argv, {"step", "bookmark", "open"}, {"json", "last", "nodes"});
  if (a.help()) {
    std::cout << kStateHelp;
    return 0;
  }
  if (!a.ok()) return usageError("trace state", a.error());
  if (a.positional().size() != 1) return usageError("trace state", "expected one FILE");
  const int chosen = (a.has("step") ? 1 : 0) + (a.has("last") ? 1 : 0) + (a.has("bookmark") ? 1 : 0);
  if (chosen != 1) return usageError("trace state", "give exactly one of --step K, --last or --bookmark NAME");
  const auto step = a.integer("step");
  const auto open = a.integer("open");
  if (!a.ok()) return usageError("trace state", a.error());
  if (step && *step < 0) return usageError("trace state", "--step must be >= 0");
  if (open && *open < 0) return usageError("trace state", "--open must be >= 0");
  auto session = DebugSession::openFile(a.positional()[0], {.problem = std::nullopt, .follow = false, .findProblem = false});
  if (!session) return fail("state", session.error());
  const Trace& trace = session->trace();
  if (trace.origin().recovered) std::cerr << "hyposcope trace state: note: " << trace.origin().recoveryMessage << "\n";
  if (trace.size() == 0) return fail("state", makeError(ErrorKind::Invalid, "the trace holds no events"));
  std::uint64_t k = 0;
  if (step) {
    k = static_cast<std::uint64_t>(*step);
  } else if (a.has("last")) {
    k = trace.size() - 1;
  } else {
    const std::string name = *a.get("bookmark");
    const auto at = session->bookmark(name);
    if (!at) return fail("state", makeError(ErrorKind::Invalid, "no bookmark named '" + name + "' in the trace"));
    k = *at;
  }
  auto state = session->stateAt(k);
  if (!state) return fail("state", state.error());
  for (const auto& w : session->replay().warnings()) std::cerr << "hyposcope trace state: warning: " << w << "\n";
  if (a.has("json")) {
    StateJsonOptions o;
    o.openLimit = open ? static_cast<std::size_t>(*open) : 50;
    o.allNodes = a.has("nodes");
    std::cout << stateToJson(*state, o).dump(2) << "\n";
    return 0;
  }
  const std::size_t limit = open ? static_cast<std::size_t>(*open) : 10;
  const Event& e = state->event();
  std::cout << "step:            " << k << " of " << trace.size() << " (" << eventKindName(e.payload) << ", context "
            << e.context << ", t " << num(e.time) << " s)\n"
            << "mode:            " << modeName(state->mode()) << ", " << state->hypothesisCount() << " hypotheses\n"
            << "iteration:       " << state->iteration() << ", epsilon " << num(state->epsilon()) << "\n"
            << "context stack:  ";
  for (ContextId c : state->contextStack()) {
    const TraceContext* tc = trace.context(c);
    std::cout << " " << (c == 0 ? std::string("main") : "reroute " + std::to_string(c) +
                         (tc && tc->hypothesis ? " (h" + std::to_string(*tc->hypothesis) + ")" : std::string()));
  }
  std::cout << "\n";
  for (ContextId c : state->contextStack()) {
    const auto counts = state->statusCounts(c);
    std::cout << (c == 0 ? std::string("main") : "reroute " + std::to_string(c)) << ": " << state->nodeCount(c)
              << " nodes";
    for (std::size_t s = 0; s < kReplayStatusCount; ++s) {
      std::cout << (s == 0 ? " (" : ", ") << replayStatusName(static_cast<ReplayStatus>(s)) << " " << counts[s];
    }
    std::cout << ")\n";
    const auto list = state->openList(c, limit);
    std::cout << "  open list" << (limit && counts[1] > limit ? " (first " + std::to_string(limit) + ")" : std::string())
              << ":\n";
    for (NodeId id : list) {
      const ReplayNode n = state->node(id, c);
      std::cout << "    " << pad(std::to_string(id), 8) << " f " << pad(num(n.f), 10) << " g " << pad(num(n.g), 10)
                << " h " << pad(num(n.h), 10) << " (" << n.state.x << ", " << n.state.y << ", heading "
                << int(n.state.heading) << ", speed " << int(n.state.speed) << ")" << (n.candidate ? " candidate" : "")
                << "\n";
    }
  }
  if (const SolutionImproved* sol = state->bestSolution()) {
    std::cout << "best solution:   cost " << num(sol->cost) << ", primary duration " << num(sol->primaryDuration)
              << " s, epsilon " << num(sol->epsilon) << " (event " << *state->bestSolutionEvent() << ")\n";
  } else {
    std::cout << "best solution:   none yet\n";
  }
  for (const HypothesisState& h : state->hypotheses()) {
    std::cout << "hypothesis " << h.hypothesis << ":    ";
    if (!h.evaluated) {
      std::cout << "no goal evaluated yet\n";
      continue;
    }
    std::cout << "goal node " << h.goalNode;
    if (h.divergenceNode == kNoNode) {
      std::cout << ", path valid";
    } else {
      std::cout << ", diverges at node " << h.divergenceNode;
      if (h.rerouteFinished) std::cout << ", reroute from " << h.rerouteFrom << (h.rerouteSucceeded ? " succeeded" : " failed");
    }
    if (h.cost) std::cout << ", cost " << num(*h.cost);
    std::cout << "\n";
  }
  return 0;
}

int runDiff(const Argv& argv) {
  Args a(argv, {}, {"json"});
  if (a.help()) {
    std::cout << kDiffHelp;
    return 0;
  }
  if (!a.ok()) return usageError("trace diff", a.error());
  if (a.positional().size() != 2) return usageError("trace diff", "expected two trace files A B");
  auto ta = Trace::load(a.positional()[0]);
  if (!ta) return fail("diff", ta.error());
  auto tb = Trace::load(a.positional()[1]);
  if (!tb) return fail("diff", tb.error());
  auto d = diffTraces(*ta, *tb);
  if (!d) return fail("diff", d.error());
  if (a.has("json")) {
    std::cout << diffToJson(*d).dump(2) << "\n";
    return 0;
  }
  auto side = [&](const char* name, const std::string& file, const TraceDiffSide& s) {
    std::cout << name << ": " << file << " (" << s.mode << ")\n"
              << "  expansions " << s.expansions << ", distinct states " << s.distinctExpanded << ", only here "
              << s.onlyHere << ", planning " << num(s.planningTime) << " s, finish "
              << (s.finish ? std::string(finishReasonName(*s.finish)) : std::string("-")) << "\n";
    if (s.solution) {
      std::cout << "  solution: cost " << num(s.solution->cost) << ", primary duration " << num(s.solution->primaryDuration)
                << " s, " << s.solutionStates.size() << " states\n";
    } else {
      std::cout << "  solution: none\n";
    }
  };
  side("A", a.positional()[0], d->a);
  side("B", a.positional()[1], d->b);
  std::cout << "expanded by both: " << d->commonExpanded << " states\n";
  if (d->firstDivergingExpansion) {
    std::cout << "first diverging expansion: #" << *d->firstDivergingExpansion << " (event "
              << (d->firstDivergingEventA ? std::to_string(*d->firstDivergingEventA) : "-") << " in A, "
              << (d->firstDivergingEventB ? std::to_string(*d->firstDivergingEventB) : "-") << " in B)\n";
  } else {
    std::cout << "the expansion sequences are identical\n";
  }
  std::cout << "same solution path: " << (d->sameSolutionPath ? "yes" : "no") << "\n";
  return 0;
}

}  // namespace

int runTrace(const Argv& args) {
  if (args.empty()) {
    std::cerr << kTraceHelp;
    return 2;
  }
  const std::string& sub = args[0];
  const Argv rest(args.begin() + 1, args.end());
  if (sub == "--help" || sub == "-h" || sub == "help") {
    std::cout << kTraceHelp;
    return 0;
  }
  if (sub == "info") return runInfo(rest);
  if (sub == "export") return runExport(rest);
  if (sub == "bookmark") return runBookmark(rest);
  if (sub == "bookmarks") return runBookmarks(rest);
  if (sub == "state") return runState(rest);
  if (sub == "diff") return runDiff(rest);
  return usageError("trace", "unknown subcommand '" + sub + "'");
}

}  // namespace hyposcope::cli
