// hyposcope trace: inspect and export trace files. A thin front end over the Trace model.
//   trace info FILE [--json]
//   trace export FILE --format jsonl|json|chrome [--from K] [--to K] [--kinds a,b] [-o OUT]
//   trace bookmark FILE NAME STEP
//   trace bookmarks FILE
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "hyposcope/trace.hpp"
#include "hyposcope/trace_file.hpp"
#include "hyposcope/trace_json.hpp"

namespace hyposcope::cli {
namespace {

constexpr const char* kTraceHelp =
    "Usage: hyposcope trace <subcommand> [options]\n\n"
    "Subcommands:\n"
    "  info FILE [--json]          format version, writer, problem, counts per kind, contexts,\n"
    "                              duration, solution, and whether the file was recovered\n"
    "  export FILE --format F      write events as jsonl, json or chrome (Perfetto timeline)\n"
    "  bookmark FILE NAME STEP     append a named bookmark at event index STEP\n"
    "  bookmarks FILE              list the bookmarks\n\n"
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
    std::cout << "  " << pad(std::string(kEventKindNames[k]), 24) << t.count(k) << "\n";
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
  if (auto r = appendTraceBookmark(a.positional()[0], a.positional()[1], index); !r) return fail("bookmark", r.error());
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
  auto file = TraceFile::open(a.positional()[0]);
  if (!file) return fail("bookmarks", file.error());
  for (const auto& b : file->bookmarks()) std::cout << b.eventIndex << "\t" << b.name << "\n";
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
  return usageError("trace", "unknown subcommand '" + sub + "'");
}

}  // namespace hyposcope::cli
