// The event list's model: which events pass the filter (kind and context), the row of an event
// and the text of a row. Rows are formatted only when drawn (the window asks for the visible
// ones through ImGuiListClipper); with no filter there is no row table at all, and a filter's
// table grows with the trace instead of being rebuilt.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hyposcope/trace/trace.hpp"

namespace hyposcope::viewer {

struct EventFilter {
  enum class Contexts : std::uint8_t { All, Main, Reroutes, One };
  std::array<bool, kEventKindCount> kinds = allKinds();
  Contexts contexts = Contexts::All;
  ContextId context = 0;  // for Contexts::One

  [[nodiscard]] static std::array<bool, kEventKindCount> allKinds() {
    std::array<bool, kEventKindCount> a{};
    a.fill(true);
    return a;
  }
  [[nodiscard]] bool passesEverything() const;
  [[nodiscard]] bool passes(const Event& e) const;
  bool operator==(const EventFilter&) const = default;
};

class EventListModel {
 public:
  void setFilter(const EventFilter& filter);
  [[nodiscard]] const EventFilter& filter() const { return filter_; }
  // Takes in the events the trace gained (or starts again for another trace).
  void update(const Trace& trace);
  [[nodiscard]] std::size_t rowCount() const;
  [[nodiscard]] std::uint64_t eventAt(std::size_t row) const;
  // The row showing event k, or the last row before it when k is filtered out; nullopt when none.
  [[nodiscard]] std::optional<std::size_t> rowOf(std::uint64_t k) const;

 private:
  EventFilter filter_;
  std::vector<std::uint64_t> rows_;  // unused while the filter passes everything
  std::uint64_t scanned_ = 0;
  std::uint64_t total_ = 0;
  const Trace* trace_ = nullptr;
};

// The columns of one row.
struct EventRow {
  std::string index;
  std::string kind;
  std::string context;
  std::string fields;  // the key fields: "node 12  g 3.25  h 4.10"
};
[[nodiscard]] EventRow formatEventRow(const Trace& trace, std::uint64_t k);
// "main" or "reroute 4 (h1)".
[[nodiscard]] std::string contextLabel(const Trace& trace, ContextId c);
// The key fields of one event, as formatEventRow shows them.
[[nodiscard]] std::string eventFields(const Event& e);

}  // namespace hyposcope::viewer
