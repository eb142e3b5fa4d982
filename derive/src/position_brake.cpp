// The brake pre-trajectory for a start outside the limits (docs/method.md section 3), UP form:
// the state is too fast or accelerates too much, so the brake ramps with jerk -jMax (t1)
// and may hold the acceleration it reached (t2). Each piece ends where its condition says
// the state is back inside; the runtime picks the piece (the first condition met).
#include "derive/case_derivation.hpp"
#include "derive/phase_integration.hpp"
#include "derive/solve.hpp"

namespace otgen::derive {

using GiNaC::ex;
using GiNaC::lst;

namespace {

enum class RampEnd { ToAMax, ToAMin, PastPeakToVMax, PastPeakToVMinEnvelope };
enum class HoldEnd { None, ToVMin, ToVMaxEnvelope, ToVMax, ToVMinEnvelope };

struct BrakeSpec {
  const char* name;
  RampEnd ramp;
  HoldEnd hold;
};

// In the order of the generated table (the runtime calls them by name).
constexpr BrakeSpec kBrakes[] = {
    {"ACC_TO_AMAX", RampEnd::ToAMax, HoldEnd::None},
    {"ACC_TO_AMAX_HOLD_TO_VMIN", RampEnd::ToAMax, HoldEnd::ToVMin},
    {"ACC_TO_AMAX_HOLD_TO_VMAX_ENVELOPE", RampEnd::ToAMax, HoldEnd::ToVMaxEnvelope},
    {"VEL_TO_VMAX", RampEnd::PastPeakToVMax, HoldEnd::None},
    {"VEL_TO_VMIN_ENVELOPE", RampEnd::PastPeakToVMinEnvelope, HoldEnd::None},
    {"VEL_TO_AMIN_HOLD_TO_VMAX", RampEnd::ToAMin, HoldEnd::ToVMax},
    {"VEL_TO_AMIN_HOLD_TO_VMIN_ENVELOPE", RampEnd::ToAMin, HoldEnd::ToVMinEnvelope},
};

}  // namespace

std::vector<CaseDerivation> derive_position_brake(const Symbols& s) {
  std::vector<CaseDerivation> cases;
  for (const BrakeSpec& spec : kBrakes) {
    CaseDerivation c;
    c.family = "position_brake";
    c.limits = spec.name;
    c.jerk_signs = {-1, 0, 0, 0, 0, 0, 0};
    const ex t2 = spec.hold == HoldEnd::None ? ex(0) : ex(s.t2);
    const std::array<ex, 7> t = {s.t1, t2, 0, 0, 0, 0, 0};
    const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);
    const SymbolicState& ramp = states[0];
    const SymbolicState& end = states[1];

    lst known;
    switch (spec.ramp) {
      case RampEnd::ToAMax:
        known.append(s.t1 == solve_linear(ramp.a - s.aMax, s.t1));
        break;
      case RampEnd::ToAMin:
        known.append(s.t1 == solve_linear(ramp.a - s.aMin, s.t1));
        break;
      case RampEnd::PastPeakToVMax:
      case RampEnd::PastPeakToVMinEnvelope: {
        // t1 = a0 + S: S >= 0 is the time since the acceleration crossed zero, which makes
        // the velocity condition a pure quadratic in S.
        const ex at = ramp.v.subs(s.t1 == s.a0 + s.S);
        const ex acc = ramp.a.subs(s.t1 == s.a0 + s.S);
        const ex condition = spec.ramp == RampEnd::PastPeakToVMax
                                 ? at - s.vMax
                                 : at - GiNaC::pow(acc, 2) / 2 - s.vMin;
        c.definitions.push_back(solve_pure_quadratic(GiNaC::expand(condition), s.S, 1));
        known.append(s.t1 == s.a0 + s.S);
        break;
      }
    }
    const ex v = end.v.subs(known), a = end.a.subs(known);
    switch (spec.hold) {
      case HoldEnd::None:
        break;
      case HoldEnd::ToVMin:
        known.append(s.t2 == solve_linear(v - s.vMin, s.t2));
        break;
      case HoldEnd::ToVMaxEnvelope:
        known.append(s.t2 == solve_linear(v + GiNaC::pow(a, 2) / 2 - s.vMax, s.t2));
        break;
      case HoldEnd::ToVMax:
        known.append(s.t2 == solve_linear(v - s.vMax, s.t2));
        break;
      case HoldEnd::ToVMinEnvelope:
        known.append(s.t2 == solve_linear(v - GiNaC::pow(a, 2) / 2 - s.vMin, s.t2));
        break;
    }
    for (std::size_t k = 0; k < 7; ++k) c.durations[k] = GiNaC::normal(t[k].subs(known));
    cases.push_back(c);
  }
  return cases;
}

std::vector<CaseDerivation> derive_all(const Symbols& s) {
  std::vector<CaseDerivation> all = derive_position_step1(s);
  for (auto& c : derive_velocity_step1(s)) all.push_back(c);
  for (auto& c : derive_position_brake(s)) all.push_back(c);
  for (auto& c : derive_position_step2(s)) all.push_back(c);
  for (auto& c : derive_velocity_step2(s)) all.push_back(c);
  for (auto& c : derive_free_step1(s)) all.push_back(c);
  return all;
}

}  // namespace otgen::derive
