// The exact reference of one axis: every valid time-optimal-candidate profile of a problem
// whose start is inside the limits, and the true minimum duration, from the derive
// library's own case equations (polynomial coefficients, square-root definitions and
// back-substitution, as GiNaC expressions) evaluated on the problem's exact inputs — every
// double is a rational — at 60 digits:
//
// - normalization without rounding: lengths are scaled by 1/jmax (jerk 1, times unchanged,
//   every input stays rational) and measured from p0; direction DOWN negates the states and
//   swaps the limits, as the runtime does;
// - the 8 UDDU reached-limit cases in both directions (the runtime's Step-1 search; the
//   UDUD templates on request), the 2 UD cases in both directions for the velocity
//   interface, and the zero-duration profile of a start equal to its target;
// - a polynomial case: the coefficients exactly in rationals, every real root isolated
//   exactly (real_roots.hpp; the whole real line, not only the derived admissible interval,
//   so a root on an interval bound cannot be lost) and refined to 60 digits;
//   square-root definitions from their exact radicand;
// - every candidate validated by integrating its phases at that precision
//   (exact_profile.hpp): durations >= 0 up to 1e-30 relative, end state on the target up to
//   1e-25, limits kept (interior velocity extrema included) up to 1e-25 relative.
#pragma once

#include <cln/float.h>
#include <cln/real.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "exact_profile.hpp"

namespace otgen::exact {

// One axis; every field is taken as the exact rational value of the double.
struct ExactProblem {
  double p0 = 0, v0 = 0, a0 = 0, pf = 0, vf = 0, af = 0;
  double vmax = 1, vmin = -1, amax = 1, amin = -1, jmax = 1;
  bool velocity_interface = false;  // only vf and af count; no velocity limits
};

struct ExactProfile {
  std::string case_name;  // e.g. "UDDU ACC0_VEL", "UD NONE", "zero"
  bool down = false;      // direction DOWN: the mirrored problem
  std::array<cln::cl_R, 7> t;
  std::array<int, 7> jerk_signs{};  // jerk of phase k is jerk_signs[k] * jmax (* -1 when down)
  cln::cl_R duration = 0;
};

enum class ExactStatus {
  Solved,
  StartOutside,   // start beyond a limit or its velocity envelope (by more than 1e-12)
  TargetOutside,  // target beyond a limit or its arrival envelope (by more than 1e-12)
  NoProfile,      // no candidate passed validation (a defect of this reference)
  InvalidInput,   // non-finite input, or limits with the wrong sign
};
const char* exact_status_name(ExactStatus status);

struct ExactSolution {
  ExactStatus status = ExactStatus::NoProfile;
  std::vector<ExactProfile> valid;  // by duration; profiles of equal duration merged
  // Diagnostics: polynomials that vanished identically for this problem (their case has a
  // continuum of candidates, none of which is tried) and candidates rejected.
  int identically_zero = 0;
  // A start or target beyond a velocity limit by rounding (up to 1e-12 of the limit, the
  // runtime's on-limit tolerance) counts as on it: the limit is widened to what it forces
  // (the velocity its acceleration carries it to), for the cases and the validation.
  bool widened = false;
  int candidates = 0;
  // With Options::keep_rejected: every candidate that failed validation, and why.
  struct Rejected {
    ExactProfile profile;  // duration: the sum of its phases
    Validation validation;
  };
  std::vector<Rejected> rejected;
  const ExactProfile& optimal() const { return valid.front(); }
};

class ExactSolver {
 public:
  struct Options {
    int digits = 60;
    bool udud = false;           // also try the UDUD templates (the runtime leaves them out)
    bool keep_rejected = false;  // diagnostics: keep the candidates validation rejected
    ValidationTolerances tolerances;
  };
  ExactSolver();  // default options
  explicit ExactSolver(const Options& options);
  ~ExactSolver();
  ExactSolver(const ExactSolver&) = delete;
  ExactSolver& operator=(const ExactSolver&) = delete;

  ExactSolution solve(const ExactProblem& problem) const;
  const Options& options() const { return options_; }

 private:
  struct Cases;
  Options options_;
  cln::float_format_t format_;
  std::unique_ptr<Cases> cases_;
};

// The exact value of a double.
cln::cl_RA exact(double x);
// Nearest double, and the rest: x = hi + lo to about 106 bits.
void split_double(const cln::cl_R& x, double& hi, double& lo);
// x printed with `digits` significant digits ("0" for zero), like %.*g without exponent
// subtleties: d.ddddde+XX.
std::string decimal(const cln::cl_R& x, int digits);

}  // namespace otgen::exact
