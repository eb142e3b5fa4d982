#include "derive/case_derivation.hpp"

#include <cctype>

namespace otgen::derive {

std::string CaseDerivation::solver_name() const {
  std::string name = family + "_" + (signs.empty() ? "" : signs + "_") + limits;
  for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return name;
}

}  // namespace otgen::derive
