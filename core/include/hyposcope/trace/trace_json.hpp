// Text forms of a trace: events as JSON (and back, for tests and tools), the JSON and JSON Lines
// exports, and a Chrome trace-event export of the search timeline that opens in Perfetto
// (ui.perfetto.dev) or chrome://tracing. Layouts are in docs/trace_format.md, "Text exports".
//
// An event is {"seq", "kind" (kEventKindNames), "context", "time" (s), "data": {fields}}. Enums are
// their names ("kept", "optimal", "gegrh"), kNoNode is null, lattice states are {"x","y","heading",
// "speed"} and non-finite doubles are the strings "NaN", "Infinity" and "-Infinity" (the protobuf
// JSON convention), so every event round-trips exactly.
#pragma once

#include <bitset>
#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "hyposcope/trace/events.hpp"
#include "hyposcope/base/result.hpp"
#include "hyposcope/trace/trace.hpp"

namespace hyposcope {

[[nodiscard]] nlohmann::json eventToJson(const Event& event);
[[nodiscard]] Result<Event> eventFromJson(const nlohmann::json& json);

// Index into kEventKindNames, or nullopt for an unknown name.
[[nodiscard]] std::optional<std::size_t> eventKindIndex(std::string_view name);
// Parses "a,b,c" into a kind set; the error names the unknown kind and lists the known ones.
[[nodiscard]] Result<std::bitset<kEventKindCount>> parseEventKinds(std::string_view commaSeparated);

struct TraceExportFilter {
  std::uint64_t from = 0;                                        // first event index included
  std::uint64_t to = std::numeric_limits<std::uint64_t>::max();  // first index excluded
  std::bitset<kEventKindCount> kinds = std::bitset<kEventKindCount>().set();
  [[nodiscard]] bool accepts(std::uint64_t index, const Event& e) const {
    return index >= from && index < to && kinds.test(e.payload.index());
  }
};

// One event per line: eventToJson plus "index" (its position in the trace).
void writeTraceJsonl(std::ostream& out, const Trace& trace, const TraceExportFilter& filter);
// {"format": "hyposcope-trace-json", "version": 1, "metadata", "origin", "summary", "events": [...]}.
[[nodiscard]] nlohmann::json traceToJson(const Trace& trace, const TraceExportFilter& filter);
// {"traceEvents": [...], "displayTimeUnit": "ms"}: one thread per search context, "X" spans for the
// search, each ARA* iteration and each reroute, instants for goals, solutions, divergences and
// revisions, and "C" counters of expansions and open-list insertions.
[[nodiscard]] nlohmann::json traceToChrome(const Trace& trace);
// A short summary (what `hyposcope trace info --json` prints).
[[nodiscard]] nlohmann::json traceSummaryJson(const Trace& trace);

}  // namespace hyposcope
