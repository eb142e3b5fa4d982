// otgen-derive: derives every case, runs the exact self-checks and prints a summary.
// Exit status 1 when any self-check fails (the build treats that as an error).
#include <iostream>

#include "derive/case_derivation.hpp"
#include "derive/self_check.hpp"

int main() {
  using namespace otgen::derive;
  const Symbols s;
  int failures = 0;
  try {
    for (const CaseDerivation& c : derive_all(s)) {
      const std::string problem = self_check(c, s);
      std::cout << c.solver_name() << ": degree " << c.degree() << ", candidates " << c.candidates()
                << (problem.empty() ? ", self-check ok" : ", SELF-CHECK FAILED: ") << problem
                << "\n";
      for (const auto& condition : c.input_conditions) {
        std::cout << "    input condition:";
        for (const GiNaC::ex& value : condition) std::cout << " " << value << " >= 0";
        std::cout << "\n";
      }
      if (!problem.empty()) ++failures;
    }
  } catch (const std::exception& e) {
    std::cerr << "otgen-derive: " << e.what() << "\n";
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
