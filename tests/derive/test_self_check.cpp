// The derive-time self-checks pass for every case, and they fail when a derivation is wrong.
#include <gtest/gtest.h>

#include "derive/case_derivation.hpp"
#include "derive/self_check.hpp"

using namespace otgen::derive;

TEST(SelfCheck, EveryStep1CasePasses) {
  const Symbols s;
  const auto cases = derive_position_step1(s);
  ASSERT_EQ(cases.size(), 16u);
  for (const auto& c : cases) EXPECT_EQ(self_check(c, s), "") << c.solver_name();
}

TEST(SelfCheck, EveryCaseOfEveryFamilyPasses) {
  const Symbols s;
  const auto all = derive_all(s);
  ASSERT_EQ(all.size(), 16u + 2u + 7u + 11u);
  for (const auto& c : all) EXPECT_EQ(self_check(c, s), "") << c.solver_name();
}

TEST(SelfCheck, DetectsAWrongDuration) {
  const Symbols s;
  for (auto c : derive_all(s)) {
    c.durations[0] += GiNaC::numeric(1, 7);
    EXPECT_NE(self_check(c, s), "") << c.solver_name();
  }
}

TEST(SelfCheck, DetectsAWrongPolynomial) {
  const Symbols s;
  for (auto c : derive_position_step1(s)) {
    if (!c.has_polynomial()) continue;
    c.coefficients[0] += GiNaC::numeric(1, 1000);
    EXPECT_NE(self_check(c, s), "") << c.solver_name();
  }
}

TEST(SelfCheck, DetectsAWrongSquareRootBranch) {
  const Symbols s;
  for (auto c : derive_all(s)) {
    if (c.definitions.empty()) continue;
    c.definitions[0].sign = -c.definitions[0].sign;
    EXPECT_NE(self_check(c, s), "") << c.solver_name();
  }
}
