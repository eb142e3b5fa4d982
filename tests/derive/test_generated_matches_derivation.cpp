// The generated C++ (Horner forms, CSE, sign folding) computes what the derivation says: both
// are evaluated at the same random inputs, GiNaC in 40-digit arithmetic.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <span>
#include <sstream>

#include "derive/case_derivation.hpp"
#include "generated/position_brake.hpp"
#include "generated/position_step1.hpp"
#include "generated/position_step2.hpp"
#include "generated/velocity_step1.hpp"
#include "generated/velocity_step2.hpp"

using namespace otgen::derive;
using GiNaC::ex;

namespace {

double eval(const ex& e, const GiNaC::lst& at) {
  const ex v = GiNaC::evalf(e.subs(at));
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return NAN;
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

void expect_close(double got, double want, const std::string& what) {
  EXPECT_NEAR(got, want, 1e-9 * std::max(1.0, std::abs(want))) << what;
}

}  // namespace

// A family's generated dispatch, to compare case by case with its derivations.
struct Family {
  std::vector<CaseDerivation> cases;
  int (*polynomial)(int, const otgen::generated::CaseInput&, otgen::generated::CasePolynomial&);
  bool (*durations)(int, const otgen::generated::CaseInput&, double, otgen::generated::Durations&);
};

TEST(GeneratedMatchesDerivation, RandomInputs) {
  GiNaC::Digits = 40;
  const Symbols s;
  namespace g = otgen::generated;
  const Family families[] = {
      {derive_position_step1(s), g::position_step1_polynomial, g::position_step1_durations},
      {derive_velocity_step1(s), g::velocity_step1_polynomial, g::velocity_step1_durations},
      {derive_position_brake(s), g::position_brake_polynomial, g::position_brake_durations},
      {derive_position_step2(s), g::position_step2_polynomial, g::position_step2_durations},
  };
  ASSERT_EQ(static_cast<int>(families[0].cases.size()), g::kPositionStep1CaseCount);
  ASSERT_EQ(static_cast<int>(families[1].cases.size()), g::kVelocityStep1CaseCount);
  ASSERT_EQ(static_cast<int>(families[2].cases.size()), g::kPositionBrakeCaseCount);
  ASSERT_EQ(static_cast<int>(families[3].cases.size()), g::kPositionStep2CaseCount);
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> sym(-1.0, 1.0), pos(0.2, 2.0);
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const g::CaseInput in{3 * sym(rng),   sym(rng),     0.5 * sym(rng), sym(rng),
                          0.5 * sym(rng), 1 + pos(rng), -1 - pos(rng),  1.0,
                          -pos(rng),      5 * pos(rng)};
    GiNaC::lst at{s.tf == in.tf,     s.dp == in.dp,    s.v0 == in.v0,     s.a0 == in.a0,
                  s.vf == in.vf,     s.af == in.af,    s.vMax == in.vMax, s.vMin == in.vMin,
                  s.aMax == in.aMax, s.aMin == in.aMin};
    const double u = sym(rng);
    for (const Family& family : families) {
      for (int i = 0; i < static_cast<int>(family.cases.size()); ++i) {
        const CaseDerivation& c = family.cases[i];
        const std::string name = c.solver_name();
        GiNaC::lst known = at;
        bool real = true;
        for (const Definition& d : c.definitions) {
          const double arg = eval(d.value, known);
          if (!(arg >= 0.0)) real = false;
          known.append(d.name == (d.is_sqrt ? d.sign * std::sqrt(std::max(arg, 0.0)) : arg));
        }
        if (!real) continue;
        g::CasePolynomial poly;
        const int degree = family.polynomial(i, in, poly);
        ASSERT_EQ(degree, c.degree()) << name;
        for (int k = 0; k <= degree && c.has_polynomial(); ++k) {
          expect_close(poly.c[k], eval(c.coefficients[k], known), name + " c" + std::to_string(k));
        }
        known.append(s.u == u);
        g::Durations t;
        if (!family.durations(i, in, u, t)) continue;
        for (int k = 0; k < 7; ++k) {
          expect_close(t[k], eval(c.durations[k], known), name + " t" + std::to_string(k + 1));
        }
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 2000);
}

namespace {

bool name_has_word(const std::string& name, const std::string& word) {
  std::istringstream in(name);
  std::string w;
  while (std::getline(in, w, '_')) {
    if (w == word) return true;
  }
  return false;
}

otgen::generated::PhaseShape phase_shape(char c) {
  using otgen::generated::PhaseShape;
  switch (c) {
    case 'R':
      return PhaseShape::Ramp;
    case 'F':
      return PhaseShape::FreeHold;
    case 'L':
      return PhaseShape::LimitHold;
    case 'Z':
      return PhaseShape::ZeroHold;
    default:
      return PhaseShape::None;
  }
}

// The typed fields of a generated table say what the derivation's names and shape say.
void expect_typed_table(const std::vector<CaseDerivation>& cases,
                        std::span<const otgen::generated::CaseInfo> table) {
  namespace g = otgen::generated;
  ASSERT_EQ(cases.size(), table.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseDerivation& c = cases[i];
    const g::CaseInfo& info = table[i];
    const std::string name = c.solver_name();
    EXPECT_EQ(info.solver, name);
    EXPECT_EQ(info.signs_name, c.signs) << name;
    EXPECT_EQ(info.limits_name, c.limits) << name;
    const g::CaseSigns signs = c.signs == "UD"     ? g::CaseSigns::UD
                               : c.signs == "UDDU" ? g::CaseSigns::UDDU
                               : c.signs == "UDUD" ? g::CaseSigns::UDUD
                                                   : g::CaseSigns::None;
    EXPECT_EQ(info.signs, signs) << name;
    EXPECT_EQ(info.limits.acc0, name_has_word(c.limits, "ACC0")) << name;
    EXPECT_EQ(info.limits.acc1, name_has_word(c.limits, "ACC1")) << name;
    EXPECT_EQ(info.limits.vel, name_has_word(c.limits, "VEL")) << name;
    const bool step1 = c.family == "position_step1";
    const g::FinalPiece piece = !step1                         ? g::FinalPiece::None
                                : c.limits == "RAMP"           ? g::FinalPiece::Ramp
                                : c.limits == "HOLD"           ? g::FinalPiece::Hold
                                : c.limits == "CRUISE"         ? g::FinalPiece::Cruise
                                : c.limits == "PAIR_FROM_P"    ? g::FinalPiece::RampPairFromPosition
                                : c.limits == "HOLD_RAMP"      ? g::FinalPiece::HoldRamp
                                : c.limits == "RAMP_HOLD_RAMP" ? g::FinalPiece::RampHoldRamp
                                                               : g::FinalPiece::None;
    EXPECT_EQ(info.final_piece, piece) << name;
    EXPECT_EQ(info.degree, c.degree()) << name;
    EXPECT_EQ(info.jerk_signs, c.jerk_signs) << name;
    EXPECT_EQ(info.has_shape, !c.shape.empty()) << name;
    for (std::size_t k = 0; k < g::kPhases; ++k) {
      const g::PhaseShape want = c.shape.empty() ? g::PhaseShape::None : phase_shape(c.shape[k]);
      EXPECT_EQ(info.shape[k], want) << name << " phase " << k + 1;
    }
  }
}

}  // namespace

TEST(GeneratedMatchesDerivation, TypedTableProperties) {
  const Symbols s;
  namespace g = otgen::generated;
  expect_typed_table(derive_position_step1(s), g::kPositionStep1Cases);
  expect_typed_table(derive_velocity_step1(s), g::kVelocityStep1Cases);
  expect_typed_table(derive_position_brake(s), g::kPositionBrakeCases);
  expect_typed_table(derive_position_step2(s), g::kPositionStep2Cases);
  expect_typed_table(derive_velocity_step2(s), g::kVelocityStep2Cases);
  // The case enums name the table's indices.
  EXPECT_EQ(g::kPositionStep1Cases[static_cast<int>(g::PositionStep1Case::UdduRamp)].final_piece,
            g::FinalPiece::Ramp);
  EXPECT_STREQ(
      g::kPositionStep2Cases[static_cast<int>(g::PositionStep2Case::UdudT123567Acc0Acc1)].solver,
      "position_step2_udud_t123567_acc0_acc1");
}
