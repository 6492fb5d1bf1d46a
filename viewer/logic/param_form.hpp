// The parameter panel's model, generated from the planner's declared parameters
// (parameterSpecs(), params.hpp): the mode, how many hypotheses (maps) to plan with, and every
// declared number with its range. apply() writes them into a copy of the problem through the
// problem reader, so the panel accepts exactly what a problem file may say.
#pragma once

#include <string>
#include <vector>

#include "hyposcope/base/result.hpp"
#include "hyposcope/problem/params.hpp"
#include "hyposcope/problem/problem.hpp"

namespace hyposcope::viewer {

struct ParamField {
  const ParamSpec* spec = nullptr;
  double value = 0.0;
  [[nodiscard]] bool integer() const;
};

class ParamForm {
 public:
  [[nodiscard]] static ParamForm fromProblem(const Problem& problem);
  [[nodiscard]] std::vector<ParamField>& fields() { return fields_; }
  [[nodiscard]] const std::vector<ParamField>& fields() const { return fields_; }
  Mode mode = Mode::GEGRH;
  int hypotheses = 1;     // the newest maps planned with, 1 .. maxHypotheses
  int maxHypotheses = 1;  // the maps the problem has
  // The field of group.name (nullptr when none).
  [[nodiscard]] ParamField* field(std::string_view group, std::string_view name);
  // The problem with these values; errors name the field and its declared range.
  [[nodiscard]] Result<Problem> apply(const Problem& problem) const;

 private:
  std::vector<ParamField> fields_;
};

}  // namespace hyposcope::viewer
