#include "param_form.hpp"

#include <cmath>

namespace hyposcope::viewer {

bool ParamField::integer() const {
  return spec != nullptr && (spec->name == "clock_check_interval" || spec->name == "unknown_cost" ||
                             spec->name == "reroute_max_expansions");
}

ParamForm ParamForm::fromProblem(const Problem& problem) {
  ParamForm form;
  const nlohmann::json doc = problemToJson(problem, true);
  for (const ParamSpec& s : parameterSpecs()) {
    ParamField f{&s, s.defaultValue};
    const std::string group(s.group), name(s.name);
    if (doc.contains(group) && doc[group].contains(name) && doc[group][name].is_number()) {
      f.value = doc[group][name].get<double>();
    }
    form.fields_.push_back(f);
  }
  form.mode = problem.planner.mode;
  form.maxHypotheses = static_cast<int>(std::max<std::size_t>(1, problem.mapPaths.size()));
  form.hypotheses = form.maxHypotheses;
  return form;
}

ParamField* ParamForm::field(std::string_view group, std::string_view name) {
  for (auto& f : fields_) {
    if (f.spec->group == group && f.spec->name == name) return &f;
  }
  return nullptr;
}

Result<Problem> ParamForm::apply(const Problem& problem) const {
  nlohmann::json doc = problemToJson(problem, true);
  for (const ParamField& f : fields_) {
    const std::string group(f.spec->group), name(f.spec->name);
    if (f.integer()) {
      if (f.value != std::floor(f.value)) {
        return makeError(ErrorKind::Invalid, group + "." + name + " must be a whole number");
      }
      doc[group][name] = static_cast<std::int64_t>(f.value);
    } else {
      doc[group][name] = f.value;
    }
  }
  doc["planner"]["mode"] = std::string(modeName(mode));
  if (doc.contains("maps") && doc["maps"].is_array()) {
    const auto n = static_cast<std::size_t>(std::max(1, hypotheses));
    if (n > doc["maps"].size()) {
      return makeError(ErrorKind::Invalid, "the problem has " + std::to_string(doc["maps"].size()) +
                                               " maps; cannot plan with " + std::to_string(n) + " hypotheses");
    }
    nlohmann::json maps = nlohmann::json::array();
    for (std::size_t i = 0; i < n; ++i) maps.push_back(doc["maps"][i]);
    doc["maps"] = maps;
  }
  const std::filesystem::path base = problem.mapDir.empty() ? std::filesystem::current_path() : problem.mapDir;
  auto out = parseProblem(doc.dump(), base, problem.name.empty() ? "parameters" : problem.name);
  if (!out) return out.error();
  out->sourceFile = problem.sourceFile;
  return out;
}

}  // namespace hyposcope::viewer
