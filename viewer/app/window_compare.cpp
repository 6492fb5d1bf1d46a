// The compare window: a second trace of the same problem (a file, or the problem planned in
// another mode) beside the first, both final solutions drawn, and the trace diff (expansions,
// states only one of them expanded, where they first diverged, the solutions' costs).
#include <imgui.h>

#include <cstdio>

#include "viewer_app.hpp"

namespace hyposcope::viewer {
namespace {

// Both final scenes' primary panels side by side; the second solution also drawn over the first.
Result<Scene> compareScene(CompareWindowState& c, DebugSession& a, DebugSession& b) {
  const auto source = a.sceneSource();
  if (!source) return makeError(ErrorKind::Invalid, "the first trace has no problem: its maps are needed to draw");
  if (!c.builderA) c.builderA.emplace(source);
  if (!c.builderB) c.builderB.emplace(source);
  TraceViewOptions o;
  o.panels = {{{0}, ""}};
  o.layers = {"maps", "expansions", "solution", "start_goal"};
  auto sa = a.stateAt(a.size() - 1);
  auto sb = b.stateAt(b.size() - 1);
  if (!sa) return sa.error();
  if (!sb) return sb.error();
  auto ra = c.builderA->update(*sa, o);
  if (!ra) return ra.error();
  Scene scene = **ra;
  auto rb = c.builderB->update(*sb, o);
  if (!rb) return rb.error();
  Panel second = (*rb)->panels.at(0);
  scene.panels.at(0).title = "A: " + std::string(modeName(a.mode()));
  second.title = "B: " + std::string(modeName(b.mode()));
  constexpr std::string_view kSolution = "result/solution";
  for (const Layer& l : second.layers) {
    const auto at = l.path.find(kSolution);
    if (at == std::string::npos) continue;
    Layer copy = l;
    // Keeps the sub-layers apart (solution/reverse, solution/cusps with reverse driving).
    copy.path = "compare/solution_b" + l.path.substr(at + kSolution.size());
    if (auto* pl = std::get_if<PolylineLayer>(&copy.content)) {
      pl->style.color = Palette::paper().everyHypothesis;
      pl->style.dash = Dash{};
    }
    scene.panels[0].layers.push_back(std::move(copy));
  }
  scene.panels.push_back(std::move(second));
  return scene;
}

void diffText(const TraceDiff& d) {
  auto side = [](const char* name, const TraceDiffSide& s) {
    ImGui::Text("%s %-6s  %llu expansions, %llu distinct, %llu only here;  solution %s;  %.3f s", name, s.mode.c_str(),
                static_cast<unsigned long long>(s.expansions), static_cast<unsigned long long>(s.distinctExpanded),
                static_cast<unsigned long long>(s.onlyHere), s.solution ? std::to_string(s.solution->cost).c_str() : "none",
                s.planningTime);
  };
  side("A", d.a);
  side("B", d.b);
  ImGui::Text("%llu states expanded by both;  same solution path: %s", static_cast<unsigned long long>(d.commonExpanded),
              d.sameSolutionPath ? "yes" : "no");
  if (d.firstDivergingExpansion) {
    ImGui::Text("first different expansion: #%llu (event %llu in A, %llu in B)",
                static_cast<unsigned long long>(*d.firstDivergingExpansion),
                static_cast<unsigned long long>(d.firstDivergingEventA.value_or(0)),
                static_cast<unsigned long long>(d.firstDivergingEventB.value_or(0)));
  }
}

}  // namespace

void drawCompareWindow(ViewerApp& app) {
  ImGui::SetNextWindowSize(ImVec2(1000, 640), ImGuiCond_FirstUseEver);
  ViewerDocument& doc = app.doc;
  if (!ImGui::Begin("Compare", &doc.state.windows.compare)) {
    ImGui::End();
    return;
  }
  const char* modes[] = {"sh", "veh", "peh", "geh", "gegrh"};
  ImGui::SetNextItemWidth(90);
  ImGui::Combo("##mode", &app.dialogs.compareMode, modes, 5);
  ImGui::SameLine();
  if (ImGui::Button("Plan in this mode")) doc.planCompare(kAllModes[app.dialogs.compareMode]);
  ImGui::SameLine();
  if (ImGui::Button("Open a trace...")) {
    app.dialogs.openAsCompare = true;
    doc.state.windows.openFile = true;
  }
  DebugSession* a = doc.session();
  DebugSession* b = doc.compareSession();
  if (a == nullptr || b == nullptr) {
    ImGui::TextDisabled("plan the open problem in another mode, or open a second trace of it");
    ImGui::End();
    return;
  }
  if (b->status().growing || a->status().growing || !doc.diff()) {
    ImGui::Text("planning... %llu events", static_cast<unsigned long long>(b->size()));
    ImGui::End();
    return;
  }
  if (!doc.diff()->ok()) {
    ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", doc.diff()->error().message.c_str());
    ImGui::End();
    return;
  }
  diffText(doc.diff()->value());
  const std::uint64_t key = a->size() * 1000003ull + b->size();
  if (app.compare.builtFor != key) {
    auto s = compareScene(app.compare, *a, *b);
    app.compare.error = s ? "" : s.error().message;
    if (s) app.compare.scene = std::move(*s);
    app.compare.builtFor = key;
  }
  if (!app.compare.error.empty()) {
    ImGui::TextWrapped("%s", app.compare.error.c_str());
    ImGui::End();
    return;
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const int w = std::max(16, static_cast<int>(avail.x)), h = std::max(16, static_cast<int>(avail.y));
  CompareWindowState& c = app.compare;
  if (c.drawnFor != key || c.canvas.width() != w || c.canvas.height() != h) {
    if (auto r = c.canvas.draw(app.renderer, c.scene, w, h); !r) {
      ImGui::TextWrapped("cannot draw: %s", r.error().message.c_str());
      ImGui::End();
      return;
    }
    c.drawnFor = key;
  }
  c.canvas.show(static_cast<float>(w), static_cast<float>(h));
  ImGui::End();
}

}  // namespace hyposcope::viewer
