// The generated C++ (Horner forms, CSE, sign folding) computes what the derivation says: both
// are evaluated at the same random inputs, GiNaC in 40-digit arithmetic.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "derive/case_derivation.hpp"
#include "generated/position_brake.hpp"
#include "generated/position_step1.hpp"
#include "generated/position_step2.hpp"
#include "generated/velocity_step1.hpp"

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
