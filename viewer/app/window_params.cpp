// The parameters window, generated from the planner's declared parameters (parameterSpecs():
// name, unit, range, help): the mode, the hypotheses, every number, and Re-plan.
#include <imgui.h>

#include "viewer_app.hpp"

namespace hyposcope::viewer {

void drawParametersWindow(ViewerApp& app) {
  ImGui::SetNextWindowSize(ImVec2(460, 560), ImGuiCond_FirstUseEver);
  ViewerDocument& doc = app.doc;
  if (!ImGui::Begin("Parameters", &doc.state.windows.parameters)) {
    ImGui::End();
    return;
  }
  const Problem* problem = doc.problem();
  if (problem == nullptr) {
    ImGui::TextDisabled("no problem: open a problem file, or a trace whose problem can be found");
    ImGui::End();
    return;
  }
  if (!app.dialogs.params || app.dialogs.paramsOf != problem) {
    app.dialogs.params = ParamForm::fromProblem(*problem);
    app.dialogs.paramsOf = problem;
  }
  ParamForm& form = *app.dialogs.params;
  int mode = 0;
  for (int i = 0; i < 5; ++i) mode = kAllModes[i] == form.mode ? i : mode;
  const char* modes[] = {"sh", "veh", "peh", "geh", "gegrh"};
  if (ImGui::Combo("mode", &mode, modes, 5)) form.mode = kAllModes[mode];
  ImGui::SliderInt("hypotheses", &form.hypotheses, 1, form.maxHypotheses);
  std::string_view group;
  for (ParamField& f : form.fields()) {
    if (f.spec->group != group) {
      group = f.spec->group;
      ImGui::Separator();
      ImGui::TextDisabled("%s", std::string(group).c_str());
    }
    const std::string label = std::string(f.spec->name) + (f.spec->unit.empty() ? "" : " (" + std::string(f.spec->unit) + ")");
    ImGui::SetNextItemWidth(140);
    if (f.integer()) {
      ImGui::InputDouble(label.c_str(), &f.value, 1.0, 100.0, "%.0f");
    } else {
      ImGui::InputDouble(label.c_str(), &f.value, 0.0, 0.0, "%.4g");
    }
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("%s\n[%g, %g]", std::string(f.spec->help).c_str(), f.spec->min, f.spec->max);
    }
    if (f.value < f.spec->min || f.value > f.spec->max) {
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "outside [%g, %g]", f.spec->min, f.spec->max);
    }
  }
  ImGui::Separator();
  if (ImGui::Button("Re-plan")) {
    auto p = form.apply(*problem);
    if (!p) {
      doc.inform(Message::Level::Error, "parameters: " + p.error().message);
    } else {
      const std::string label = problem->name.empty() ? "the problem" : problem->name;
      app.dialogs.params.reset();
      doc.plan(std::move(*p), std::nullopt, label);
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Reset")) app.dialogs.params.reset();
  ImGui::End();
}

}  // namespace hyposcope::viewer
