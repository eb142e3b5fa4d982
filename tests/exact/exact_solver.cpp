#include "exact_solver.hpp"

#include <cln/dfloat.h>
#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/rational.h>
#include <cln/rational_ring.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "compiled_expression.hpp"
#include "derive/case_derivation.hpp"
#include "real_roots.hpp"

namespace otgen::exact {

namespace {

struct CompiledDefinition {
  int slot = -1;
  CompiledExpression value;
  bool is_sqrt = false;
  int sign = 1;
};

struct CompiledCase {
  std::string name;  // "UDDU ACC0_VEL"
  std::array<int, 7> jerk_signs{};
  std::vector<CompiledDefinition> definitions;
  std::vector<CompiledExpression> coefficients;  // empty: explicit durations
  std::array<CompiledExpression, 7> durations;
};

CompiledCase compile_case(const derive::CaseDerivation& c, VariableTable& table) {
  CompiledCase out;
  out.name = c.signs + " " + c.limits;
  out.jerk_signs = c.jerk_signs;
  // Even powers of a square-root definition are its radicand: exact rationals instead of a
  // rounded root squared (a radicand that is exactly zero, e.g. a target on the velocity
  // limit, would otherwise come out as +-1e-60 and lose its root).
  GiNaC::lst squares;
  const auto rational_squares = [&](const GiNaC::ex& e) {
    return squares.nops() == 0 ? e : e.subs(squares, GiNaC::subs_options::algebraic);
  };
  for (const derive::Definition& d : c.definitions) {
    out.definitions.push_back({table.slot(d.name),
                               CompiledExpression(rational_squares(d.value), table), d.is_sqrt,
                               d.sign});
    if (d.is_sqrt) squares.append(GiNaC::pow(d.name, 2) == d.value);
  }
  for (const GiNaC::ex& k : c.coefficients) {
    out.coefficients.emplace_back(rational_squares(k), table);
  }
  for (std::size_t k = 0; k < 7; ++k) {
    out.durations[k] = CompiledExpression(rational_squares(c.durations[k]), table);
  }
  return out;
}

bool is_rational(const cln::cl_R& x) { return cln:: instanceof (x, cln::cl_RA_ring); }

}  // namespace

struct ExactSolver::Cases {
  derive::Symbols symbols;
  VariableTable table;
  int dp, v0, a0, vf, af, vMax, vMin, aMax, aMin, u;
  std::vector<CompiledCase> position, velocity;
  std::vector<int> definition_slots;
};

const char* exact_status_name(ExactStatus status) {
  switch (status) {
    case ExactStatus::Solved:
      return "ok";
    case ExactStatus::StartOutside:
      return "start_outside";
    case ExactStatus::TargetOutside:
      return "target_outside";
    case ExactStatus::NoProfile:
      return "no_profile";
    case ExactStatus::InvalidInput:
      return "invalid_input";
  }
  return "?";
}

cln::cl_RA exact(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("exact: not a finite number");
  return cln::rational(cln::cl_DF(x));
}

void split_double(const cln::cl_R& x, double& hi, double& lo) {
  hi = cln::double_approx(x);
  lo = cln::double_approx(x - exact(hi));
}

std::string decimal(const cln::cl_R& x, int digits) {
  if (cln::zerop(x)) return "0";
  const cln::cl_RA r = cln::rational(x);
  const cln::cl_RA magnitude = cln::abs(r);
  // The decimal exponent e with 10^e <= |x| < 10^(e+1), from the binary lengths (|x| may
  // lie far outside the range of a double), corrected.
  const long binary = static_cast<long>(cln::integer_length(cln::numerator(magnitude))) -
                      static_cast<long>(cln::integer_length(cln::denominator(magnitude)));
  long e = static_cast<long>(std::floor(static_cast<double>(binary) * 0.30102999566398120));
  const auto power = [](long n) {  // CLN's expt_pos needs a positive exponent
    if (n == 0) return cln::cl_RA(1);
    return n > 0 ? cln::cl_RA(cln::expt_pos(cln::cl_I(10), n))
                 : cln::cl_RA(1) / cln::expt_pos(cln::cl_I(10), -n);
  };
  while (power(e) > magnitude) --e;
  while (power(e + 1) <= magnitude) ++e;
  cln::cl_I mantissa = cln::round1(magnitude * power(digits - 1 - e));
  if (mantissa >= cln::expt_pos(cln::cl_I(10), digits)) {  // rounded up to 10^digits
    mantissa = cln::round1(mantissa, 10);
    ++e;
  }
  std::ostringstream text;
  text << mantissa;
  std::string m = text.str();
  std::string out = cln::minusp(r) ? "-" : "";
  out += m.substr(0, 1);
  if (m.size() > 1) out += "." + m.substr(1);
  out += (e < 0 ? "e-" : "e+");
  const std::string exponent = std::to_string(e < 0 ? -e : e);
  out += (exponent.size() < 2 ? "0" : "") + exponent;
  return out;
}

ExactSolver::ExactSolver() : ExactSolver(Options{}) {}

ExactSolver::ExactSolver(const Options& options)
    : options_(options), format_(cln::float_format(options.digits)), cases_(new Cases) {
  Cases& c = *cases_;
  const derive::Symbols& s = c.symbols;
  c.dp = c.table.slot(s.dp);
  c.v0 = c.table.slot(s.v0);
  c.a0 = c.table.slot(s.a0);
  c.vf = c.table.slot(s.vf);
  c.af = c.table.slot(s.af);
  c.vMax = c.table.slot(s.vMax);
  c.vMin = c.table.slot(s.vMin);
  c.aMax = c.table.slot(s.aMax);
  c.aMin = c.table.slot(s.aMin);
  c.u = c.table.slot(s.u);
  for (const derive::CaseDerivation& d : derive::derive_position_step1(s)) {
    if (d.signs == "UDDU" || options.udud) c.position.push_back(compile_case(d, c.table));
  }
  for (const derive::CaseDerivation& d : derive::derive_velocity_step1(s)) {
    c.velocity.push_back(compile_case(d, c.table));
  }
  for (const auto* list : {&c.position, &c.velocity}) {
    for (const CompiledCase& k : *list) {
      for (const CompiledDefinition& d : k.definitions) c.definition_slots.push_back(d.slot);
    }
  }
}

ExactSolver::~ExactSolver() = default;

namespace {

// The problem in the derivation's variables for one direction: lengths / jmax from p0,
// negated and with swapped limits for DOWN.
struct Normalized {
  cln::cl_RA dp, v0, a0, vf, af, vMax, vMin, aMax, aMin;
};

Normalized normalize(const ExactProblem& p, bool down) {
  const cln::cl_RA j = exact(p.jmax);
  const cln::cl_RA s = down ? -1 : 1;
  Normalized n;
  n.dp = s * (exact(p.pf) - exact(p.p0)) / j;
  n.v0 = s * exact(p.v0) / j;
  n.a0 = s * exact(p.a0) / j;
  n.vf = s * exact(p.vf) / j;
  n.af = s * exact(p.af) / j;
  n.vMax = (down ? -exact(p.vmin) : exact(p.vmax)) / j;
  n.vMin = (down ? -exact(p.vmax) : exact(p.vmin)) / j;
  n.aMax = (down ? -exact(p.amin) : exact(p.amax)) / j;
  n.aMin = (down ? -exact(p.amax) : exact(p.amin)) / j;
  return n;
}

bool within(const cln::cl_RA& x, const cln::cl_RA& low, const cln::cl_RA& high) {
  return x >= low && x <= high;
}

// The velocity range a state forces on every profile through it (UP normalization, jerk
// 1): its own velocity and, where its acceleration carries the velocity further, the turning
// point v + a|a|/2 (departure) or the velocity it came from (arrival).
struct ForcedVelocity {
  cln::cl_RA low, high;
};

ForcedVelocity forced_velocity(const cln::cl_RA& v, const cln::cl_RA& a, bool arrival) {
  const cln::cl_RA swing = a * a / 2;
  const bool rising = arrival ? cln::minusp(a) : cln::plusp(a);
  const bool falling = arrival ? cln::plusp(a) : cln::minusp(a);
  return {falling ? v - swing : v, rising ? v + swing : v};
}

// A state within this much of its velocity limit (relative to the limit) beyond it counts
// as on it: the runtime's tolerance for a start or target on a limit. A state "on the
// envelope edge" computed in doubles, v = vmax - a^2 / (2 jmax), is off by rounding.
constexpr double kOnLimit = 1e-12;

// Whether the state keeps the acceleration limits exactly and the velocity limits up to
// kOnLimit; widens `limits` to the velocity it forces.
bool admit_state(const cln::cl_RA& v, const cln::cl_RA& a, bool arrival, const Normalized& n,
                 bool velocity_limits, ExactLimits& limits) {
  if (!within(a, n.aMin, n.aMax)) return false;
  if (!velocity_limits) return true;
  const ForcedVelocity f = forced_velocity(v, a, arrival);
  const cln::cl_RA slack = exact(kOnLimit);
  if (f.high > n.vMax * (1 + slack) || f.low < n.vMin * (1 + slack)) return false;
  limits.vmax = cln::max(limits.vmax, f.high);
  limits.vmin = cln::min(limits.vmin, f.low);
  return true;
}

}  // namespace

ExactSolution ExactSolver::solve(const ExactProblem& problem) const {
  ExactSolution out;
  for (double x : {problem.p0, problem.v0, problem.a0, problem.pf, problem.vf, problem.af,
                   problem.vmax, problem.vmin, problem.amax, problem.amin, problem.jmax}) {
    if (!std::isfinite(x)) {
      out.status = ExactStatus::InvalidInput;
      return out;
    }
  }
  if (!(problem.vmax > 0 && problem.vmin < 0 && problem.amax > 0 && problem.amin < 0 &&
        problem.jmax > 0)) {
    out.status = ExactStatus::InvalidInput;
    return out;
  }
  const bool velocity = problem.velocity_interface;
  const Normalized up = normalize(problem, false);
  // The limits profiles are validated against (UP): the problem's, widened only to what a
  // start or target on a limit forces.
  ExactLimits checked{up.vMax, up.vMin, up.aMax, up.aMin, !velocity};
  if (!admit_state(up.v0, up.a0, false, up, !velocity, checked)) {
    out.status = ExactStatus::StartOutside;
    return out;
  }
  if (!admit_state(up.vf, up.af, true, up, !velocity, checked)) {
    out.status = ExactStatus::TargetOutside;
    return out;
  }
  out.widened = checked.vmax != up.vMax || checked.vmin != up.vMin;

  std::vector<ExactProfile> found;
  const bool at_target = up.v0 == up.vf && up.a0 == up.af && (velocity || cln::zerop(up.dp));
  if (at_target) {
    ExactProfile zero;
    zero.case_name = "zero";
    zero.t.fill(0);
    found.push_back(zero);
  }

  const Cases& c = *cases_;
  Environment env(c.table.size());
  for (const bool down : {false, true}) {
    // The cases cruise at (and the validation allows) the widened velocity limits: a start
    // on its envelope edge by rounding then has its first ramp of zero duration, not a
    // negative one.
    Normalized n = normalize(problem, down);
    n.vMax = cln::rational(down ? -checked.vmin : checked.vmax);
    n.vMin = cln::rational(down ? -checked.vmax : checked.vmin);
    env.set(c.dp, n.dp);
    env.set(c.v0, n.v0);
    env.set(c.a0, n.a0);
    env.set(c.vf, n.vf);
    env.set(c.af, n.af);
    env.set(c.vMax, n.vMax);
    env.set(c.vMin, n.vMin);
    env.set(c.aMax, n.aMax);
    env.set(c.aMin, n.aMin);
    const ExactState start{0, n.v0, n.a0};
    const ExactState target{n.dp, n.vf, n.af};
    const ExactLimits limits{n.vMax, n.vMin, n.aMax, n.aMin, !velocity};

    const auto try_candidate = [&](const CompiledCase& k) {
      ++out.candidates;
      ExactProfile profile;
      profile.case_name = k.name;
      profile.down = down;
      profile.jerk_signs = k.jerk_signs;
      std::array<cln::cl_R, 7> jerk;
      for (std::size_t i = 0; i < 7; ++i) {
        const std::optional<cln::cl_R> d = k.durations[i].evaluate(env, format_);
        if (!d) return;
        profile.t[i] = *d;
        jerk[i] = k.jerk_signs[i];
      }
      const Validation v =
          validate_profile(start, target, !velocity, profile.t, jerk, limits, options_.tolerances);
      profile.duration = v.duration;
      if (!v.valid) {
        if (options_.keep_rejected) out.rejected.push_back({profile, v});
        return;
      }
      found.push_back(profile);
    };

    for (const CompiledCase& k : velocity ? c.velocity : c.position) {
      env.clear(c.u);
      for (int slot : c.definition_slots) env.clear(slot);
      bool defined = true;
      for (const CompiledDefinition& d : k.definitions) {
        std::optional<cln::cl_R> value = d.value.evaluate(env, format_);
        if (value && d.is_sqrt) {
          if (cln::minusp(*value)) {
            value.reset();
          } else {
            cln::cl_RA root;
            if (is_rational(*value) && cln::sqrtp(cln::the<cln::cl_RA>(*value), &root)) {
              value = d.sign * root;
            } else {
              value =
                  d.sign *
                  cln::sqrt(is_rational(*value)
                                ? cln::cl_R(cln::cl_float(cln::the<cln::cl_RA>(*value), format_))
                                : *value);
            }
          }
        }
        if (!value) {
          defined = false;
          break;
        }
        env.set(d.slot, *value);
      }
      if (!defined) continue;
      if (k.coefficients.empty()) {
        try_candidate(k);
        continue;
      }
      std::vector<cln::cl_RA> coefficients;
      for (const CompiledExpression& e : k.coefficients) {
        const std::optional<cln::cl_R> value = e.evaluate(env, format_);
        if (!value) {
          defined = false;
          break;
        }
        // A coefficient through a square-root definition (UDUD only) is irrational: its
        // 60-digit value, taken as a rational, isolates the roots to that precision.
        coefficients.push_back(cln::rational(*value));
      }
      if (!defined) continue;
      const RealRoots roots = real_roots(coefficients, format_);
      if (roots.identically_zero) ++out.identically_zero;
      for (const cln::cl_R& root : roots.roots) {
        env.set(c.u, root);
        try_candidate(k);
      }
    }
  }

  std::stable_sort(found.begin(), found.end(), [](const ExactProfile& a, const ExactProfile& b) {
    return a.duration < b.duration;
  });
  // The same profile often comes out of several cases (a profile on a case boundary).
  const cln::cl_R same = cln::expt(cln::cl_float(10, format_), -40);
  for (const ExactProfile& p : found) {
    if (!out.valid.empty() &&
        cln::abs(p.duration - out.valid.back().duration) <= same * cln::abs(p.duration)) {
      continue;
    }
    out.valid.push_back(p);
  }
  out.status = out.valid.empty() ? ExactStatus::NoProfile : ExactStatus::Solved;
  return out;
}

}  // namespace otgen::exact
