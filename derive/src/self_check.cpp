#include "derive/self_check.hpp"

#include <sstream>

#include "derive/phase_integration.hpp"

namespace otgen::derive {

using GiNaC::ex;
using GiNaC::lst;
using GiNaC::numeric;

namespace {

bool has_limit(const std::string& limits, const std::string& part) {
  if (part == "ACC0") return limits.find("ACC0") != std::string::npos;
  if (part == "ACC1") return limits.find("ACC1") != std::string::npos;
  return limits.find("VEL") != std::string::npos;
}

// A profile of the case's shape with small rational durations, as the true answer.
std::array<ex, 7> true_durations(const CaseDerivation& c, const ex& a0) {
  const bool acc0 = has_limit(c.limits, "ACC0"), acc1 = has_limit(c.limits, "ACC1");
  const bool vel = has_limit(c.limits, "VEL");
  std::array<ex, 7> t;
  t[0] = numeric(1, 2);
  const bool hold0 = acc0 || c.limits.find("PLATEAU0") != std::string::npos;
  const bool hold1 = acc1 || c.limits.find("PLATEAU1") != std::string::npos;
  t[1] = hold0 ? numeric(1, 3) : numeric(0);
  const ex a1 = a0 + c.jerk_signs[0] * t[0];
  if (vel) {
    t[2] = a1;  // down to zero acceleration before the cruise
    t[3] = numeric(2, 5);
    // Where both plateaus sit at the same limit, the second peak must equal the first.
    const bool same_limit = acc0 && acc1 && c.jerk_signs[4] > 0;
    // A second plateau at aMax (UDUD) without the first one there must peak above it.
    const bool second_higher = !acc0 && acc1 && c.jerk_signs[4] > 0;
    t[4] = same_limit ? a1 : second_higher ? a1 + numeric(1, 4) : ex(numeric(1, 2));
  } else {
    const bool same_limit = acc0 && acc1 && c.jerk_signs[2] > 0;
    t[2] = same_limit ? numeric(0) : numeric(5, 4);
    t[3] = 0;
    t[4] = 0;
  }
  t[5] = hold1 ? numeric(1, 4) : numeric(0);
  t[6] = c.last_ramp_pinned ? numeric(0) : numeric(3, 4);
  return t;
}

// A known profile of the case's shape and the inputs it solves exactly.
struct Instance {
  std::array<ex, 7> t;
  lst inputs;
  ex A1, A5, S, V3;  // the true values of the levels the definitions and u stand for
};

Instance step1_instance(const CaseDerivation& c, const Symbols& s) {
  Instance in;
  // (A negative peak: the ramp up from a0 = -1 ends at -1/2, the ramp down at -7/4.)
  const bool negative_peak = c.limits.find("NEGATIVE_PEAK") != std::string::npos;
  const ex a0 = negative_peak ? ex(-1) : ex(numeric(1, 4)), v0 = numeric(-1, 3);
  in.t = true_durations(c, a0);
  if (c.family == "velocity_step1") {
    for (std::size_t k = 3; k < 7; ++k) in.t[k] = 0;  // one ramp up, a plateau, one down
  }
  const auto states = integrate_profile({0, v0, a0}, in.t, c.jerk_signs);
  const bool cruise = c.family != "velocity_step1" && has_limit(c.limits, "VEL");
  const bool vel = c.family == "position_step1" && cruise;  // the cruise at vMax
  in.A1 = states[0].a;
  in.A5 = cruise ? states[4].a : states[2].a;
  in.V3 = states[2].v;
  const ex V3 = states[2].v;

  // Reached limits take the profile's levels; the others sit well away.
  const numeric n1 = GiNaC::ex_to<numeric>(in.A1), n5 = GiNaC::ex_to<numeric>(in.A5);
  ex aMax = ex(n1 > n5 ? n1 : n5) + 1;
  ex aMin = ex(n1 < n5 ? n1 : n5) - 1;
  if (has_limit(c.limits, "ACC0")) aMax = in.A1;
  if (has_limit(c.limits, "ACC1")) {
    const int ramp = cruise ? c.jerk_signs[4] : c.jerk_signs[2];
    (ramp > 0 ? aMax : aMin) = in.A5;
  }
  const ex vMax = vel ? V3 : V3 + 5;
  in.inputs = lst{s.dp == states[6].p,   s.v0 == v0,          s.a0 == a0,
                  s.vf == states[6].v,   s.af == states[6].a, s.vMax == vMax,
                  s.vMin == numeric(-7), s.aMax == aMax,      s.aMin == aMin};
  ex total = 0;
  for (const ex& tk : in.t) total += tk;
  in.inputs.append(s.tf == total);
  return in;
}

// Brakes: a ramp with jerk -1 (and a hold) whose end sets the limit its condition names.
Instance brake_instance(const CaseDerivation& c, const Symbols& s) {
  Instance in;
  const std::string& n = c.limits;
  const bool to_amax = n.rfind("ACC_TO_AMAX", 0) == 0, to_amin = n.find("TO_AMIN") != n.npos;
  const ex a0 = to_amax ? ex(2) : ex(numeric(1, 2)), v0 = numeric(1, 3);
  in.t = {to_amax   ? ex(numeric(1, 2))
          : to_amin ? ex(2)
                    : ex(numeric(3, 2)),
          n.find("HOLD") != n.npos ? ex(numeric(1, 3)) : ex(0),
          0,
          0,
          0,
          0,
          0};
  const auto states = integrate_profile({0, v0, a0}, in.t, c.jerk_signs);
  const ex v1 = states[0].v, a1 = states[0].a, v2 = states[1].v;
  ex vMax = 100, vMin = -100, aMax = 100, aMin = -100;
  if (to_amax) aMax = a1;
  if (to_amin) aMin = a1;
  const auto ends_with = [&](const std::string& tail) {
    return n.size() >= tail.size() && n.compare(n.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (n == "VEL_TO_VMAX") vMax = v1;
  if (n == "VEL_TO_VMIN_ENVELOPE") vMin = v1 - GiNaC::pow(a1, 2) / 2;
  if (ends_with("HOLD_TO_VMIN")) vMin = v2;
  if (ends_with("HOLD_TO_VMAX")) vMax = v2;
  if (ends_with("HOLD_TO_VMAX_ENVELOPE")) vMax = v2 + GiNaC::pow(a1, 2) / 2;
  if (ends_with("HOLD_TO_VMIN_ENVELOPE")) vMin = v2 - GiNaC::pow(a1, 2) / 2;
  in.S = in.t[0] - a0;
  in.inputs = lst{s.dp == 0,      s.v0 == v0,     s.a0 == a0,     s.vf == 0,     s.af == 0,
                  s.vMax == vMax, s.vMin == vMin, s.aMax == aMax, s.aMin == aMin};
  return in;
}

// A case that carries its own exact profile (an enumerated shape).
Instance known_instance(const CaseDerivation& c, const Symbols& s) {
  const CaseDerivation::KnownProfile& k = *c.known;
  Instance in;
  in.t = k.t;
  const auto states = integrate_profile({0, k.v0, k.a0}, in.t, c.jerk_signs);
  ex total = 0;
  for (const ex& tk : in.t) total += tk;
  in.inputs =
      lst{s.dp == states[6].p, s.v0 == k.v0,     s.a0 == k.a0,           s.vf == states[6].v,
          s.af == states[6].a, s.vMax == k.vMax, s.vMin == numeric(-50), s.aMax == k.aMax,
          s.aMin == k.aMin,    s.tf == total};
  in.A1 = states[0].a;  // the level after phase 1 (a peak that a definition may give)
  in.A5 = k.A5;
  return in;
}

}  // namespace

std::string self_check(const CaseDerivation& c, const Symbols& s) {
  std::ostringstream err;
  const Instance instance = c.known                        ? known_instance(c, s)
                            : c.family == "position_brake" ? brake_instance(c, s)
                                                           : step1_instance(c, s);
  const auto& t = instance.t;
  const lst& inputs = instance.inputs;
  const ex A1 = instance.A1, A5 = instance.A5;
  lst known = inputs;
  for (const Definition& d : c.definitions) {
    const ex arg = d.value.subs(known);
    const ex value = d.is_sqrt ? ex(d.sign * GiNaC::sqrt(arg)).eval() : arg;
    const ex expected = d.name == s.A1 ? A1 : d.name == s.S ? instance.S : A5;
    if (!GiNaC::normal(value - expected).is_zero()) {
      err << "definition " << d.name << " = " << value << ", expected " << expected << "; ";
    }
    known.append(d.name == value);
  }
  if (c.has_polynomial()) {
    ex u_true;
    switch (c.known ? -2 : c.root_phase) {
      case -2:
        u_true = c.known->u;
        break;
      case 0:
        u_true = A1;
        break;
      case 1:
        u_true = t[1];
        break;
      case 2:
        u_true = t[2];
        break;
      case 3:
        u_true = instance.V3;
        break;
      case 4:
        u_true = A1 - A5;
        break;
      default:
        u_true = A5;
        break;
    }
    ex p = 0;
    for (std::size_t k = 0; k < c.coefficients.size(); ++k) {
      p += c.coefficients[k].subs(known) * GiNaC::pow(u_true, static_cast<int>(k));
    }
    if (!GiNaC::normal(p).is_zero()) err << "polynomial at the true root is " << p << "; ";
    for (const ex& lo : c.lower_bounds) {
      const ex d = GiNaC::normal(u_true - lo.subs(known));
      if (GiNaC::ex_to<numeric>(d).is_negative()) err << "root below bound " << lo << "; ";
    }
    for (const ex& hi : c.upper_bounds) {
      const ex d = GiNaC::normal(hi.subs(known) - u_true);
      if (GiNaC::ex_to<numeric>(d).is_negative()) err << "root above bound " << hi << "; ";
    }
    known.append(s.u == u_true);
  }
  // Every input condition holds for the case's own exact profile.
  for (const auto& condition : c.input_conditions) {
    bool holds = false;
    for (const ex& alternative : condition) {
      const ex value = GiNaC::normal(alternative.subs(known));
      holds = holds || (GiNaC::is_a<numeric>(value) && !GiNaC::ex_to<numeric>(value).is_negative());
    }
    if (!holds) err << "an input condition fails (" << condition.front() << "); ";
  }
  for (std::size_t k = 0; k < 7; ++k) {
    const ex got = GiNaC::normal(c.durations[k].subs(known));
    if (!GiNaC::normal(got - t[k]).is_zero()) {
      err << "t" << k + 1 << " = " << got << ", expected " << t[k] << "; ";
    }
  }
  return err.str();
}

}  // namespace otgen::derive
