// The derive-time self-checks pass for every case, and they fail when a derivation is wrong.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "derive/case_derivation.hpp"
#include "derive/self_check.hpp"

using namespace otgen::derive;

TEST(SelfCheck, EveryStep1CasePasses) {
  const Symbols s;
  const auto cases = derive_position_step1(s);
  // Both signs times 8 reached-limit cases; ramp, hold, cruise; the ramp pair; hold and ramp;
  // ramp, hold and ramp.
  ASSERT_EQ(cases.size(), 16u + 6u);
  for (const auto& c : cases) EXPECT_EQ(self_check(c, s), "") << c.solver_name();
}

TEST(SelfCheck, EveryCaseOfEveryFamilyPasses) {
  const Symbols s;
  const auto all = derive_all(s);
  // (The velocity interface's Step 1: ACC0, NONE and NONE with a negative peak.)
  ASSERT_EQ(all.size(), 22u + 3u + 7u + derive_position_step2(s).size() +
                            derive_velocity_step2(s).size() + derive_free_step1(s).size());
  for (const auto& c : all) EXPECT_EQ(self_check(c, s), "") << c.solver_name();
}

// Free target components (derive/src/free_step1.cpp): free a, the eight reached-limit cases
// (NONE with either level as the unknown);
// free v and free v, a, four each (no ACC1); the velocity interface's free a, two. Their
// profiles end early: the phases the optimality conditions remove are identically zero.
TEST(SelfCheck, FreeComponentCasesEndEarly) {
  const Symbols s;
  const auto cases = derive_free_step1(s);
  ASSERT_EQ(cases.size(), 8u + 1u + 4u + 4u + 2u);  // (free a NONE twice: both unknowns)
  std::set<std::string> names;
  for (const auto& c : cases) {
    names.insert(c.solver_name());
    std::size_t first_gone = 6;  // free a: t7
    if (c.family == "position_free_v") first_gone = 5;
    if (c.family == "position_free_va") first_gone = 4;
    if (c.family == "velocity_free_a") first_gone = 2;
    for (std::size_t k = first_gone; k < 7; ++k) {
      EXPECT_TRUE(c.durations[k].is_zero()) << c.solver_name() << " t" << k + 1;
    }
    EXPECT_FALSE(c.durations[0].is_zero()) << c.solver_name();
    EXPECT_EQ(self_check(c, s), "") << c.solver_name();
  }
  EXPECT_EQ(names.size(), cases.size());
}

// Step 2 is enumerated; the reached-limit shapes (Beul & Behnke's synchronized cases among
// them) must be there under their names, the others beside them.
TEST(SelfCheck, Step2HasEveryReachedLimitShape) {
  const Symbols s;
  std::set<std::string> names;
  for (const auto& c : derive_position_step2(s)) names.insert(c.solver_name());
  for (const char* signs : {"uddu", "udud"}) {
    for (const char* limits :
         {"acc0_acc1_vel", "acc1_vel", "acc0_vel", "vel", "acc0_plateau1", "plateau1"}) {
      const std::string name = std::string("position_step2_") + signs + "_" + limits;
      EXPECT_EQ(names.count(name), 1u) << name;
    }
  }
  EXPECT_EQ(names.count("position_step2_uddu_plateau0"), 1u);
  EXPECT_EQ(names.count("position_step2_uddu_plateau0_acc1"), 1u);
  EXPECT_GT(names.size(), 40u);  // the shapes without a reached-limit name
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
  for (auto c : derive_all(s)) {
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
