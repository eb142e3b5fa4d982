// Step 2 (fixed duration tf) of the position interface, by enumeration of shapes. A shape is
// a set of phases of the 7-phase template that have a duration, and for each hold between
// two ramps where its acceleration sits: free, at the limit its ramp heads for, or at zero
// (the cruise of phase 4). The unknowns are the hold durations and the free levels between
// ramps (the ramps follow linearly from the levels); the duration, the final velocity and
// the final position are the three equations, so shapes with exactly three unknowns are
// square. Besides the reached-limit cases with a free cruise velocity or plateau level
// (Beul & Behnke's synchronized cases among them) these include holds at a free level in
// the middle of the profile and four ramps without a hold, which long durations with a
// moving target need.
//
// The holds come out of the duration and the velocity where those are linear in them, so a
// long hold is as accurate as the duration; the position is the polynomial.
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "derive/case_derivation.hpp"
#include "derive/phase_integration.hpp"
#include "derive/solve.hpp"

namespace otgen::derive {

using GiNaC::ex;
using GiNaC::lst;
using GiNaC::numeric;

namespace {

enum class Level { Free, Limit, Zero };

struct Shape {
  bool udud = false;
  bool velocity = false;  // the velocity interface: no position equation, two unknowns
  std::array<bool, 7> active{};
  std::array<Level, 7> hold{};  // for active holds (phases 2, 4, 6)

  // "T1345_VEL": the active phases (1-based) and the constrained holds, in the words of the
  // reached-limit names (ACC0: phase 2 at its limit, ACC1: phase 6, VEL: phase 4 at zero;
  // ACC_MID: phase 4 at a limit).
  std::string name() const {
    std::ostringstream n;
    n << "T";
    for (int k = 0; k < 7; ++k) {
      if (active[k]) n << k + 1;
    }
    if (active[1] && hold[1] == Level::Limit) n << "_ACC0";
    if (active[3] && hold[3] == Level::Limit) n << "_ACC_MID";
    if (active[3] && hold[3] == Level::Zero) n << "_VEL";
    if (active[5] && hold[5] == Level::Limit) n << "_ACC1";
    return n.str();
  }
};

bool is_ramp(int k) { return k % 2 == 0; }

// The shapes that have a reached-limit name (docs/method.md section 1), for the tables and the
// report; the free levels of the ones without a cruise are PLATEAU (a hold at a free acceleration).
const char* reached_limit_name(const std::string& shape) {
  static const std::pair<const char*, const char*> kNames[] = {
      {"T1234567_ACC0_VEL_ACC1", "ACC0_ACC1_VEL"},
      {"T134567_VEL_ACC1", "ACC1_VEL"},
      {"T123457_ACC0_VEL", "ACC0_VEL"},
      {"T13457_VEL", "VEL"},
      {"T12367_ACC0", "ACC0_PLATEAU1"},
      {"T12367_ACC1", "PLATEAU0_ACC1"},
      {"T1237", "PLATEAU0"},
      {"T1367", "PLATEAU1"}};
  for (const auto& [from, to] : kNames) {
    if (shape == from) return to;
  }
  return nullptr;
}

// The jerk sequence a shape really has: a sign per ramp, the level kind per hold.
std::string jerk_sequence(const Shape& shape) {
  const auto signs = control_jerk_signs(shape.udud);
  std::string key;
  for (int k = 0; k < 7; ++k) {
    if (!shape.active[k]) continue;
    key.push_back(is_ramp(k) ? (signs[k] > 0 ? '+' : '-') : "FLZ"[static_cast<int>(shape.hold[k])]);
  }
  return key;
}

// A symbol per junction level (after ramp k) and the value each ramp ends on.
struct Levels {
  std::array<ex, 7> end;  // level at the end of each active ramp
  std::vector<GiNaC::symbol> free;
};

// Builds the junction levels; false when the shape is not admissible (no ramp, two ramps of
// one sign meeting without a hold or across a hold at a limit, two holds without a ramp
// between them, a constrained hold outside a junction).
bool junction_levels(const Shape& shape, const std::array<int, 7>& signs, const Symbols& s,
                     Levels& out) {
  std::vector<int> ramps;
  for (int k = 0; k < 7; k += 2) {
    if (shape.active[k]) ramps.push_back(k);
  }
  if (ramps.empty()) return false;
  // Two holds without a ramp between them are one hold.
  int last_hold = -1;
  for (int k = 1; k < 7; k += 2) {
    if (!shape.active[k]) continue;
    bool ramp_between = last_hold < 0;
    for (int r = last_hold + 1; r < k && !ramp_between; ++r) ramp_between = shape.active[r];
    if (!ramp_between) return false;
    last_hold = k;
  }
  for (int k = 1; k < 7; k += 2) {
    const bool between = shape.active[k] && k > ramps.front() && k < ramps.back();
    if (shape.active[k] && !between && shape.hold[k] != Level::Free) return false;
  }
  for (std::size_t i = 0; i + 1 < ramps.size(); ++i) {
    const int a = ramps[i], b = ramps[i + 1];
    int hold = -1;
    for (int k = a + 1; k < b; ++k) {
      if (shape.active[k]) hold = k;
    }
    if (hold < 0 && signs[a] == signs[b]) return false;
    // A hold at a limit must be left back inside it.
    if (hold >= 0 && shape.hold[hold] == Level::Limit && signs[a] == signs[b]) return false;
    if (hold < 0 || shape.hold[hold] == Level::Free) {
      static const char* const kNames[] = {"X1", "X2", "X3", "X4", "X5", "X6", "X7"};
      out.free.emplace_back(kNames[a]);
      out.end[a] = out.free.back();
    } else if (shape.hold[hold] == Level::Zero) {
      out.end[a] = 0;
    } else {
      out.end[a] = signs[a] > 0 ? ex(s.aMax) : ex(s.aMin);
    }
  }
  out.end[ramps.back()] = s.af;
  return true;
}

// A profile of the shape with exact durations, for the self-check: levels chosen in turn so
// that every ramp has a positive duration, the limits set where holds sit at them.
std::optional<CaseDerivation::KnownProfile> known_profile(const Shape& shape,
                                                          const std::array<int, 7>& signs) {
  for (const ex& a0 :
       {ex(numeric(1, 4)), ex(numeric(-1, 4)), ex(numeric(3, 4)), ex(numeric(-3, 4))}) {
    CaseDerivation::KnownProfile k;
    k.a0 = a0;
    k.v0 = numeric(-1, 3);
    ex level = a0, aMax = 0, aMin = 0, lowest = a0, highest = a0;
    bool ok = true;
    for (int p = 0; p < 7 && ok; ++p) {
      k.t[p] = 0;
      if (!shape.active[p]) continue;
      if (!is_ramp(p)) {
        k.t[p] = numeric(1, 3) + numeric(p, 11);
        continue;
      }
      int next = -1;
      for (int q = p + 1; q < 7 && next < 0; ++q) {
        if (shape.active[q]) next = q;
      }
      const Level held = next >= 0 && !is_ramp(next) ? shape.hold[next] : Level::Free;
      // Small steps to free levels, large ones to limits, so free levels stay inside.
      ex target = level + signs[p] * numeric(1, 4 * (1 + p));
      if (held == Level::Zero) target = 0;
      if (held == Level::Limit) {
        ex& limit = signs[p] > 0 ? aMax : aMin;
        target = level + signs[p] * (numeric(1) + numeric(p, 13));
        if (!limit.is_zero()) target = limit;
        limit = target;
      }
      lowest = GiNaC::ex_to<numeric>(target) < GiNaC::ex_to<numeric>(lowest) ? target : lowest;
      highest = GiNaC::ex_to<numeric>(target) > GiNaC::ex_to<numeric>(highest) ? target : highest;
      const ex t = GiNaC::normal(signs[p] * (target - level));
      if (!GiNaC::ex_to<numeric>(t).is_positive()) ok = false;
      k.t[p] = t;
      level = target;
    }
    // Free levels must stay within the limits that holds sit at.
    const auto inside = [&](const ex& x) {
      return (aMax.is_zero() || GiNaC::ex_to<numeric>(x) <= GiNaC::ex_to<numeric>(aMax)) &&
             (aMin.is_zero() || GiNaC::ex_to<numeric>(x) >= GiNaC::ex_to<numeric>(aMin));
    };
    ok = ok && inside(lowest) && inside(highest);
    if (!ok) continue;
    // Limits no hold sits at lie beyond every level.
    k.aMax = aMax.is_zero() ? highest + 1 : aMax;
    k.aMin = aMin.is_zero() ? lowest - 1 : aMin;
    return k;
  }
  return std::nullopt;
}

// With two free levels left, `alternate` keeps the other one as the unknown (the level that
// tells two nearby solutions apart is the well-conditioned unknown; which one that is
// depends on the problem, so both are generated). Returns false where that has no
// alternate.
// `swing` (two free levels X_a, X_b, position interface): the unknown is the swing
// u = X_a - X_b, where the velocity is linear in X_a + X_b (a cruise reached from both sides:
// X_a^2 - X_b^2 fixed). Neither level alone tells a symmetric pair of solutions apart (a
// double root); the swing does.
bool derive_shape(const Symbols& s, const Shape& shape, const Levels& levels, bool alternate,
                  CaseDerivation& out, bool swing = false) {
  const char* named = reached_limit_name(shape.name());
  if (shape.velocity) named = nullptr;
  CaseDerivation c =
      position_case(shape.velocity ? "velocity_step2" : "position_step2", 2, shape.udud,
                    std::string(named ? named : shape.name().c_str()) + (alternate ? "_ALT"
                                                                         : swing   ? "_SWING"
                                                                                   : ""));
  std::array<ex, 7> t;
  lst ramp_eqs, ramp_syms, holds;
  const std::array<GiNaC::symbol, 7> sym = {s.t1, s.t2, s.t3, s.t4, s.t5, s.t6, s.t7};
  for (int k = 0; k < 7; ++k) t[k] = shape.active[k] ? ex(sym[k]) : ex(0);
  const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);
  for (int k = 0; k < 7; k += 2) {
    if (!shape.active[k]) continue;
    ramp_eqs.append(states[k].a == levels.end[k]);
    ramp_syms.append(sym[k]);
  }
  for (int k = 1; k < 7; k += 2) {
    if (shape.active[k]) holds.append(sym[k]);
  }
  const ex ramps = GiNaC::lsolve(ramp_eqs, ramp_syms);
  auto sub = [&](const ex& e) { return GiNaC::normal(e.subs(ramps)); };
  ex total = 0;
  for (const ex& tk : t) total += sub(tk);
  ex duration = GiNaC::normal(total - s.tf);
  ex velocity = sub(states[6].v) - s.vf;
  ex position = sub(states[6].p) - s.dp;

  lst back;
  std::vector<GiNaC::symbol> free = levels.free;
  bool velocity_is_polynomial = false;
  int held_unknown = -1;  // with three holds the unknown is one of their durations
  GiNaC::symbol u_level;
  ex polynomial, other_value;
  bool explicit_durations = false;
  if (shape.velocity) {
    // Velocity interface: the duration and the velocity. Two holds follow from them
    // (explicit durations); one hold from the duration, leaving the velocity as the free
    // level's polynomial; without holds the duration fixes one level (the alternate: the
    // other), the velocity is the polynomial of the other.
    if (alternate && !(holds.nops() == 0 && free.size() == 2)) return false;
    if (holds.nops() == 2) {
      const ex h = GiNaC::lsolve(lst{duration == 0, velocity == 0}, holds);
      if (h.nops() != 2) throw std::runtime_error(shape.name() + ": holds not determined");
      for (std::size_t i = 0; i < h.nops(); ++i) back.append(h.op(i));
      explicit_durations = true;
    } else if (holds.nops() == 1) {
      const GiNaC::symbol& h = GiNaC::ex_to<GiNaC::symbol>(holds.op(0));
      back.append(h == solve_linear(duration, h));
      u_level = free[0];
      polynomial = GiNaC::normal(velocity.subs(back));
    } else {
      const int from_duration = alternate ? 0 : 1;
      back.append(free[from_duration] == solve_linear(duration, free[from_duration]));
      u_level = free[1 - from_duration];
      polynomial = GiNaC::normal(velocity.subs(back));
    }
  } else {
    // The duration and the velocity are linear in the holds: with two holds they give both,
    // with one the duration gives it; a shape without holds spends the duration on a level.
    if (holds.nops() == 3) {
      // The duration and the velocity give two holds in the third, preferably the cruise.
      for (const int keep : {3, 1, 5}) {
        lst pair;
        for (int k : {1, 3, 5}) {
          if (k != keep) pair.append(sym[k]);
        }
        const ex h = GiNaC::lsolve(lst{duration == 0, velocity == 0}, pair);
        if (h.nops() != 2) continue;
        for (std::size_t i = 0; i < h.nops(); ++i) back.append(h.op(i));
        position = GiNaC::normal(position.subs(h));
        held_unknown = keep;
        break;
      }
      if (held_unknown < 0) throw std::runtime_error(shape.name() + ": holds not determined");
    } else if (holds.nops() == 2) {
      const ex h = GiNaC::lsolve(lst{duration == 0, velocity == 0}, holds);
      if (h.nops() == 2) {
        for (std::size_t i = 0; i < h.nops(); ++i) back.append(h.op(i));
        position = GiNaC::normal(position.subs(h));
      } else {
        // Both holds at one level: the duration and the velocity see only their sum, so the
        // velocity is the level's polynomial and the position splits the sum (linearly).
        const GiNaC::symbol& first = GiNaC::ex_to<GiNaC::symbol>(holds.op(0));
        const GiNaC::symbol& second = GiNaC::ex_to<GiNaC::symbol>(holds.op(1));
        const ex second_value = solve_linear(duration, second);
        velocity = GiNaC::normal(velocity.subs(second == second_value));
        const ex first_value =
            solve_linear(GiNaC::normal(position.subs(second == second_value)), first);
        back.append(second == second_value);
        back.append(first == first_value);
        velocity_is_polynomial = true;
      }
    } else if (holds.nops() == 1) {
      const GiNaC::symbol& h = GiNaC::ex_to<GiNaC::symbol>(holds.op(0));
      back.append(h == solve_linear(duration, h));
      velocity = GiNaC::normal(velocity.subs(back));
      position = GiNaC::normal(position.subs(back));
    } else {
      bool solved = false;
      for (std::size_t i = free.size(); i-- > 0 && !solved;) {
        const ex d = GiNaC::expand(GiNaC::numer(duration));
        if (d.degree(free[i]) != 1) continue;
        back.append(free[i] == solve_linear(duration, free[i]));
        free.erase(free.begin() + static_cast<std::ptrdiff_t>(i));
        solved = true;
      }
      if (!solved) throw std::runtime_error("duration does not fix a level");
      velocity = GiNaC::normal(velocity.subs(back));
      position = GiNaC::normal(position.subs(back));
    }

    // One level left (u): the position is its polynomial. Two: eliminate one of them, taking
    // the choice of unknown with the lower degree.
    if (free.size() != 2 && (alternate || swing)) return false;
    if (swing) {
      const GiNaC::symbol w("w");
      const GiNaC::symbol swing_u("swing");
      const lst to_swing{free[0] == (swing_u + w) / 2, free[1] == (w - swing_u) / 2};
      const ex sum = GiNaC::expand(GiNaC::numer(GiNaC::normal(velocity.subs(to_swing))));
      if (sum.degree(w) != 1) return false;
      const ex w_of_u = solve_linear(sum, w);
      polynomial = GiNaC::normal(position.subs(to_swing).subs(w == w_of_u));
      const ex n = GiNaC::expand(GiNaC::numer(polynomial));
      if (n.degree(swing_u) > 6 || n.degree(swing_u) < 1) return false;
      back.append(free[0] == GiNaC::normal(((swing_u + w) / 2).subs(w == w_of_u)));
      back.append(free[1] == GiNaC::normal(((w - swing_u) / 2).subs(w == w_of_u)));
      u_level = swing_u;
    } else if (held_unknown >= 0) {
      u_level = sym[held_unknown];
      polynomial = position;
    } else if (free.size() == 1) {
      u_level = free[0];
      polynomial = velocity_is_polynomial ? velocity : position;
    } else {
      // Eliminating either level may work: the one that leaves the lower degree comes first,
      // the other is the alternate.
      Elimination by[2];
      int degree[2] = {0, 0};
      for (int pick = 0; pick < 2; ++pick) {
        try {
          by[pick] = eliminate(velocity, position, free[1 - pick]);
          degree[pick] = GiNaC::expand(by[pick].polynomial).degree(free[pick]);
        } catch (const std::runtime_error&) {
        }
        if (degree[pick] > 6) degree[pick] = 0;
      }
      if (degree[0] == 0 && degree[1] == 0) {
        throw std::runtime_error(shape.name() + ": no elimination of the levels");
      }
      const int first = degree[0] == 0 || (degree[1] > 0 && degree[1] < degree[0]) ? 1 : 0;
      const int pick = alternate ? 1 - first : first;
      if (degree[pick] == 0) return false;
      u_level = free[pick];
      polynomial = by[pick].polynomial;
      back.append(free[1 - pick] == by[pick].value);
    }
  }
  c.unknown = swing               ? "the swing " + free[0].get_name() + " - " + free[1].get_name()
              : held_unknown >= 0 ? "the duration of phase " + std::to_string(held_unknown + 1)
                                  : "the acceleration after phase " + u_level.get_name().substr(1);
  c.root_phase = held_unknown;
  if (!explicit_durations) {
    c.coefficients = polynomial_coefficients(polynomial.subs(u_level == s.u), s.u, s.inputs());
  }
  for (std::size_t k = 0; k < 7; ++k) {
    ex d = sub(t[k]);
    for (int pass = 0; pass < 3; ++pass) d = d.subs(back);
    c.durations[k] = GiNaC::normal(d.subs(u_level == s.u));
  }
  if (explicit_durations) {
    c.unknown.clear();
  } else if (held_unknown >= 0) {
    c.lower_bounds.push_back(0);
    c.upper_bounds.push_back(s.tf);
  } else if (swing) {
    c.lower_bounds.push_back(s.aMin - s.aMax);
    c.upper_bounds.push_back(s.aMax - s.aMin);
  } else {
    c.lower_bounds.push_back(s.aMin);
    c.upper_bounds.push_back(s.aMax);
  }
  if (!explicit_durations) add_linear_duration_bounds(c, s.u);

  auto known = known_profile(shape, c.jerk_signs);
  if (!known) throw std::runtime_error(shape.name() + ": no exact profile for the self-check");
  // The true root: the hold's duration, or the level the known profile has where u sits
  // (the end of its ramp).
  if (explicit_durations) {
    known->u = 0;
  } else if (held_unknown >= 0) {
    known->u = known->t[held_unknown];
  } else if (swing) {
    const auto states = integrate_profile({0, known->v0, known->a0}, known->t, c.jerk_signs);
    const int a = std::stoi(free[0].get_name().substr(1)) - 1;
    const int b = std::stoi(free[1].get_name().substr(1)) - 1;
    known->u = states[a].a - states[b].a;
  } else {
    const int ramp = std::stoi(u_level.get_name().substr(1)) - 1;
    const auto states = integrate_profile({0, known->v0, known->a0}, known->t, c.jerk_signs);
    known->u = states[ramp].a;
  }
  c.known = known;
  for (int k = 0; k < 7; ++k) {
    c.shape.push_back(!shape.active[k] ? '.'
                      : is_ramp(k)     ? 'R'
                                       : "FLZ"[static_cast<int>(shape.hold[k])]);
  }
  out = c;
  return true;
}

// Every admissible square shape of one interface, the named ones first: the runtime tries
// them first (they are the common ones), and where two shapes have the same jerk sequence
// (UDDU and UDUD share their first phases, a hold may sit in phase 4 or 6) the named one
// stays. The position interface has three equations, the velocity interface two.
std::vector<CaseDerivation> derive_step2(const Symbols& s, bool velocity) {
  const int unknowns = velocity ? 2 : 3;
  std::vector<std::pair<Shape, Levels>> named, others;
  for (bool udud : {false, true}) {
    const auto signs = control_jerk_signs(udud);
    for (int mask = 1; mask < 128; ++mask) {
      Shape shape;
      shape.udud = udud;
      shape.velocity = velocity;
      for (int k = 0; k < 7; ++k) shape.active[k] = (mask >> k) & 1;
      // Every combination of hold levels (zero only for the cruise of phase 4).
      const int choices[7] = {1, shape.active[1] ? 2 : 1, 1, shape.active[3] ? 3 : 1,
                              1, shape.active[5] ? 2 : 1, 1};
      for (int combo = 0; combo < choices[1] * choices[3] * choices[5]; ++combo) {
        shape.hold[1] = static_cast<Level>(combo % choices[1]);
        shape.hold[3] = static_cast<Level>((combo / choices[1]) % choices[3]);
        shape.hold[5] = static_cast<Level>(combo / (choices[1] * choices[3]));
        Levels levels;
        if (!junction_levels(shape, signs, s, levels)) continue;
        int holds = 0;
        for (int k = 1; k < 7; k += 2) holds += shape.active[k] ? 1 : 0;
        if (holds + static_cast<int>(levels.free.size()) != unknowns) continue;
        const bool is_named = !velocity && reached_limit_name(shape.name());
        (is_named ? named : others).emplace_back(shape, levels);
      }
    }
  }
  for (auto& entry : others) named.push_back(entry);
  std::set<std::string> seen;
  std::vector<CaseDerivation> cases, alternates;
  for (const auto& [shape, levels] : named) {
    if (!seen.insert(jerk_sequence(shape)).second) continue;
    CaseDerivation c;
    derive_shape(s, shape, levels, false, c);
    cases.push_back(c);
    if (derive_shape(s, shape, levels, true, c)) alternates.push_back(c);
    if (!velocity && derive_shape(s, shape, levels, false, c, true)) alternates.push_back(c);
  }
  for (CaseDerivation& c : alternates) cases.push_back(c);
  return cases;
}

}  // namespace

std::vector<CaseDerivation> derive_position_step2(const Symbols& s) {
  return derive_step2(s, false);
}

std::vector<CaseDerivation> derive_velocity_step2(const Symbols& s) {
  return derive_step2(s, true);
}

}  // namespace otgen::derive
