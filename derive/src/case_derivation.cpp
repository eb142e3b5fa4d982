#include "derive/case_derivation.hpp"

#include <cctype>

namespace otgen::derive {

std::string CaseDerivation::solver_name() const {
  std::string name = family + "_" + (signs.empty() ? "" : signs + "_") + limits;
  for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return name;
}

CaseDerivation position_case(const std::string& family, int step, bool udud,
                             const std::string& limits) {
  CaseDerivation c;
  c.family = family;
  c.step = step;
  c.signs = udud ? "UDUD" : "UDDU";
  c.limits = limits;
  c.jerk_signs = control_jerk_signs(udud);
  return c;
}

}  // namespace otgen::derive
