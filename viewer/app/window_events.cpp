// The event list: every event with its index, kind, context and key fields, filtered by kind and
// context. Only the visible rows are formatted (ImGuiListClipper), so a ten-million-event trace
// scrolls as fast as a short one. Clicking a row moves the current event; moving it elsewhere
// scrolls the list to it.
#include <imgui.h>

#include "viewer_app.hpp"

namespace hyposcope::viewer {
namespace {

// Rows per page of the list. ImGui scrolls in float pixels: beyond about 2^23 px (400 000 rows)
// a scroll position can no longer name every row, so a longer list is shown a page at a time,
// the page that holds the current event.
constexpr std::size_t kPageRows = 200000;

void filterBar(ViewerApp& app) {
  ViewerDocument& doc = app.doc;
  EventFilter f = doc.events.filter();
  if (ImGui::Button("Kinds")) ImGui::OpenPopup("kinds");
  if (ImGui::BeginPopup("kinds")) {
    if (ImGui::SmallButton("all")) f.kinds.fill(true);
    ImGui::SameLine();
    if (ImGui::SmallButton("none")) f.kinds.fill(false);
    for (std::size_t k = 0; k < kEventKindCount; ++k) {
      bool on = f.kinds[k];
      if (ImGui::Checkbox(std::string(kEventKindNames[k]).c_str(), &on)) f.kinds[k] = on;
    }
    ImGui::EndPopup();
  }
  ImGui::SameLine();
  const char* contexts[] = {"all contexts", "main search", "reroutes", "one context"};
  ImGui::SetNextItemWidth(130);
  ImGui::Combo("##ctx", &app.dialogs.contextFilter, contexts, 4);
  f.contexts = static_cast<EventFilter::Contexts>(app.dialogs.contextFilter);
  if (f.contexts == EventFilter::Contexts::One) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    ImGui::InputInt("context", &app.dialogs.contextId);
    app.dialogs.contextId = std::max(0, app.dialogs.contextId);
    f.context = static_cast<ContextId>(app.dialogs.contextId);
  }
  doc.events.setFilter(f);
  ImGui::SameLine();
  const std::size_t rows = doc.events.rowCount();
  if (rows > kPageRows) {
    const auto row = doc.events.rowOf(doc.current());
    const std::size_t base = row ? (*row / kPageRows) * kPageRows : 0;
    ImGui::TextDisabled("%zu rows; showing %zu .. %zu, the page of the current event", rows, base,
                        std::min(rows, base + kPageRows) - 1);
    ImGui::SameLine();
    if (ImGui::SmallButton("page <") && base > 0) doc.moveTo(doc.events.eventAt(base - 1));
    ImGui::SameLine();
    if (ImGui::SmallButton("page >") && base + kPageRows < rows) doc.moveTo(doc.events.eventAt(base + kPageRows));
  } else {
    ImGui::TextDisabled("%zu rows", rows);
  }
}

}  // namespace

void drawEventsWindow(ViewerApp& app, const WindowRect* tile) {
  placeWindow(tile);
  ViewerDocument& doc = app.doc;
  if (!ImGui::Begin("Events", &doc.state.windows.events)) {
    ImGui::End();
    return;
  }
  filterBar(app);
  const DebugSession* s = doc.session();
  if (s == nullptr) {
    ImGui::TextDisabled("no trace");
    ImGui::End();
    return;
  }
  const ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_Resizable | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("events", 4, flags, ImGui::GetContentRegionAvail())) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("event", ImGuiTableColumnFlags_WidthFixed, 80);
    ImGui::TableSetupColumn("kind", ImGuiTableColumnFlags_WidthFixed, 150);
    ImGui::TableSetupColumn("context", ImGuiTableColumnFlags_WidthFixed, 110);
    ImGui::TableSetupColumn("fields", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableHeadersRow();
    const float rowH = ImGui::GetTextLineHeight() + 2.0f * ImGui::GetStyle().CellPadding.y;
    const std::size_t rows = doc.events.rowCount();
    const auto currentRow = doc.events.rowOf(doc.current());
    const std::size_t base = currentRow ? (*currentRow / kPageRows) * kPageRows : 0;
    const std::size_t shown = std::min(kPageRows, rows - std::min(rows, base));
    // The current event moved elsewhere (timeline, map, keys): bring its row into view.
    if (app.dialogs.listFollowed != doc.current()) {
      if (currentRow) {
        const float y = rowH * static_cast<float>(*currentRow - base);
        const float view = ImGui::GetWindowHeight() - 2.0f * rowH;
        if (y < ImGui::GetScrollY() || y > ImGui::GetScrollY() + view) ImGui::SetScrollY(std::max(0.0f, y - view * 0.5f));
      }
      app.dialogs.listFollowed = doc.current();
    }
    const Trace& trace = s->trace();
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(shown), rowH);
    while (clipper.Step()) {
      for (int r = clipper.DisplayStart; r < clipper.DisplayEnd; ++r) {
        const std::uint64_t k = doc.events.eventAt(base + static_cast<std::size_t>(r));
        if (k >= trace.size()) continue;
        const EventRow row = formatEventRow(trace, k);
        ImGui::TableNextRow(ImGuiTableRowFlags_None, rowH);
        ImGui::TableSetColumnIndex(0);
        ImGui::PushID(r);
        if (ImGui::Selectable(row.index.c_str(), k == doc.current(), ImGuiSelectableFlags_SpanAllColumns)) {
          doc.moveTo(k);
          app.dialogs.listFollowed = k;
        }
        ImGui::PopID();
        ImGui::TableSetColumnIndex(1);
        ImGui::TextUnformatted(row.kind.c_str());
        ImGui::TableSetColumnIndex(2);
        ImGui::TextUnformatted(row.context.c_str());
        ImGui::TableSetColumnIndex(3);
        ImGui::TextUnformatted(row.fields.c_str());
      }
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace hyposcope::viewer
