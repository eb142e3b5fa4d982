// Tests of the independent verifier itself, on hand-built segment lists.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "verifier/verifier.hpp"

using namespace otgen::verify;  // the independent verifier

namespace otgen::testing {
namespace {

// Beul & Behnke, ICUAS 2017, Fig. 2: rest to rest from 0 to 5 with vmax = 1, amax = 0.5,
// jmax = 1 (symmetric limits).
constexpr State kFig2Start{0.0, 0.0, 0.0};
constexpr State kFig2Target{5.0, 0.0, 0.0};
constexpr Limits kFig2Limits{1.0, -1.0, 0.5, -0.5, 1.0};

std::vector<Segment> fig2_segments() {
  return {{0.5, 1.0}, {1.5, 0.0}, {0.5, -1.0}, {2.5, 0.0}, {0.5, -1.0}, {1.5, 0.0}, {0.5, 1.0}};
}

VerifyReport verify(const State& start, const State& target, const Limits& limits,
                    const std::vector<Segment>& segs) {
  return verify_segments(start, target, limits, segs.data(), segs.size());
}

TEST(Verifier, BeulBehnkeFig2Verifies) {
  const VerifyReport r = verify(kFig2Start, kFig2Target, kFig2Limits, fig2_segments());
  EXPECT_TRUE(ok(r)) << failures(r) << "\n" << describe(r);
  EXPECT_EQ(failures(r), "");
  EXPECT_EQ(r.segments, 7u);
  EXPECT_EQ(r.duration, 7.5L);
  EXPECT_LT(r.error_p, 1e-15);
  EXPECT_LT(r.error_v, 1e-15);
  EXPECT_EQ(r.error_a, 0.0);
  EXPECT_LE(r.limit_violation, 1e-15);
  EXPECT_NEAR(r.v_highest, 1.0, 1e-15);
  EXPECT_EQ(r.v_lowest, 0.0);
  EXPECT_EQ(r.a_highest, 0.5);
  EXPECT_EQ(r.a_lowest, -0.5);
  EXPECT_EQ(r.j_largest, 1.0);
  EXPECT_EQ(r.negative_durations, 0u);
  EXPECT_EQ(r.non_finite, 0u);
  EXPECT_EQ(r.start_violation, 0.0);
}

TEST(Verifier, ScalesAreTheDistancesTravelled) {
  // Fig. 2: p travels 5; v goes 0 -> 1 -> 0 (variation 2); a goes 0 -> 0.5 -> 0 -> -0.5 -> 0
  // (variation 2, the integral of |j| over the four jerk phases of 0.5 s).
  const VerifyReport r = verify(kFig2Start, kFig2Target, kFig2Limits, fig2_segments());
  EXPECT_NEAR(r.scale_p, 5.0, 1e-14);
  EXPECT_NEAR(r.scale_v, 2.0, 1e-14);
  EXPECT_NEAR(r.scale_a, 2.0, 1e-14);

  const Limits wide{10.0, -10.0, 10.0, -10.0, 10.0};
  // Constant deceleration through v = 0: v 3 -> -3 over 6 s, integral of |v| = 9, p back to 0.
  const VerifyReport lin = verify({0.0, 3.0, -1.0}, {0.0, -3.0, -1.0}, wide, {{6.0, 0.0}});
  EXPECT_TRUE(ok(lin)) << failures(lin);
  EXPECT_NEAR(lin.scale_p, 9.0, 1e-14);
  EXPECT_NEAR(lin.scale_v, 6.0, 1e-14);
  EXPECT_EQ(lin.scale_a, 1.0);

  // Quadratic velocity 1 - tau^2 on [0, 2]: zero at tau = 1, integral of |v| = 2/3 + 4/3.
  // a = -2 tau goes 0 -> -4 (integral 4), |j| dt = 4.
  const VerifyReport quad = verify({0.0, 1.0, 0.0}, {-2.0 / 3.0, -3.0, -4.0}, wide, {{2.0, -2.0}});
  EXPECT_TRUE(ok(quad)) << failures(quad);
  EXPECT_NEAR(quad.scale_p, 2.0, 1e-14);
  EXPECT_NEAR(quad.scale_v, 4.0, 1e-14);
  EXPECT_NEAR(quad.scale_a, 4.0, 1e-14);

  // A long cruise scales the position error but not the velocity or acceleration error.
  const VerifyReport cruise = verify({0.0, 1.0, 0.0}, {1000.0, 1.0, 0.0}, wide, {{1000.0, 0.0}});
  EXPECT_TRUE(ok(cruise)) << failures(cruise);
  EXPECT_EQ(cruise.scale_p, 1000.0);
  EXPECT_EQ(cruise.scale_v, 1.0);
  EXPECT_EQ(cruise.scale_a, 1.0);
  // 1e-7 off at 1000 is 1e-10 scaled: accepted; 1e-5 off is not.
  EXPECT_TRUE(ok(verify({0.0, 1.0, 0.0}, {1000.0 + 1e-7, 1.0, 0.0}, wide, {{1000.0, 0.0}})));
  EXPECT_FALSE(ok(verify({0.0, 1.0, 0.0}, {1000.0 + 1e-5, 1.0, 0.0}, wide, {{1000.0, 0.0}})));
}

TEST(Verifier, PerturbedFig2Fails) {
  // Lengthening any one phase by 1e-6 s moves the end state by far more than the tolerances.
  for (std::size_t k = 0; k < 7; ++k) {
    SCOPED_TRACE(k);
    std::vector<Segment> segs = fig2_segments();
    segs[k].t += 1e-6;
    const VerifyReport r = verify(kFig2Start, kFig2Target, kFig2Limits, segs);
    EXPECT_FALSE(ok(r)) << describe(r);
  }
  // A cruise phase 1e-6 s too long: only the position is off.
  std::vector<Segment> segs = fig2_segments();
  segs[3].t = 2.5 + 1e-6;
  const VerifyReport r = verify(kFig2Start, kFig2Target, kFig2Limits, segs);
  EXPECT_FALSE(ok(r));
  EXPECT_NEAR(r.error_p, 1e-6, 1e-12);
  EXPECT_LT(r.error_v, 1e-15);
  EXPECT_LE(r.limit_violation, 1e-15);
  EXPECT_NE(failures(r).find("position error"), std::string::npos) << failures(r);
  EXPECT_EQ(failures(r).find("velocity error"), std::string::npos) << failures(r);

  // A wrong jerk sign.
  segs = fig2_segments();
  segs[6].j = -1.0;
  EXPECT_FALSE(ok(verify(kFig2Start, kFig2Target, kFig2Limits, segs)));
}

TEST(Verifier, CatchesVelocityOvershootInsideASegment) {
  // From v = 0.9, a = 0.5 with jerk -1 for 1 s: a crosses zero at 0.5 s where v peaks at
  // 0.9 + 0.25 - 0.125 = 1.025 > vmax = 1, but both segment ends (v = 0.9) are inside.
  const State start{0.0, 0.9, 0.5};
  const std::vector<Segment> segs{{1.0, -1.0}};
  const State end{0.9 + 0.25 - 1.0 / 6.0, 0.9, -0.5};
  const VerifyReport r = verify(start, end, kFig2Limits, segs);
  EXPECT_FALSE(ok(r)) << describe(r);
  EXPECT_LT(r.scaled_error_p, 1e-15);
  EXPECT_EQ(r.error_v, 0.0);
  EXPECT_EQ(r.error_a, 0.0);
  EXPECT_EQ(r.violation_kind, LimitKind::VelocityMax);
  EXPECT_NEAR(r.limit_violation, 0.025, 1e-15);
  EXPECT_EQ(r.violation_segment, 0);
  EXPECT_NEAR(r.violation_time, 0.5, 1e-15);
  EXPECT_NEAR(r.violation_value, 1.025, 1e-15);
  EXPECT_NEAR(r.v_highest, 1.025, 1e-15);
  EXPECT_NE(failures(r).find("vmax"), std::string::npos) << failures(r);

  // The mirrored motion against an asymmetric lower limit vmin = -0.8: from v = -0.7 the dip
  // reaches -0.7 - 0.125 = -0.825, 0.025 / 0.8 = 0.03125 below the limit in relative terms.
  const Limits asym{1.0, -0.8, 0.5, -0.5, 1.0};
  const VerifyReport m =
      verify({0.0, -0.7, -0.5}, {-(0.7 + 0.25 - 1.0 / 6.0), -0.7, 0.5}, asym, {{1.0, 1.0}});
  EXPECT_FALSE(ok(m)) << describe(m);
  EXPECT_EQ(m.violation_kind, LimitKind::VelocityMin);
  EXPECT_NEAR(m.limit_violation, 0.03125, 1e-15);
  EXPECT_NEAR(m.v_lowest, -0.825, 1e-15);

  // A segment that stops before the extremum and stays below the limit: no false alarm.
  const VerifyReport ok_r =
      verify({0.0, 0.8, 0.5}, {0.32 + 0.04 - 0.064 / 6.0, 0.92, 0.1}, kFig2Limits, {{0.4, -1.0}});
  EXPECT_TRUE(ok(ok_r)) << failures(ok_r);
}

TEST(Verifier, CatchesAccelerationJerkAndDurationDefects) {
  const Limits lim{1.0, -1.0, 0.5, -0.5, 1.0};
  // Acceleration 0.6 > amax = 0.5 at the end of the first segment.
  const VerifyReport acc = verify({0, 0, 0}, {0.036, 0.18, 0.6}, lim, {{0.6, 1.0}});
  EXPECT_FALSE(ok(acc));
  EXPECT_EQ(acc.violation_kind, LimitKind::AccelerationMax);
  EXPECT_NEAR(acc.limit_violation, 0.2, 1e-15);
  EXPECT_LT(acc.scaled_error_p, 1e-15);

  // Jerk 1.1 > jmax = 1.
  const VerifyReport jerk =
      verify({0, 0, 0}, {1.1 / 6.0, 0.55, 1.1}, {10, -10, 10, -10, 1.0}, {{1.0, 1.1}});
  EXPECT_FALSE(ok(jerk));
  EXPECT_EQ(jerk.violation_kind, LimitKind::Jerk);
  EXPECT_NEAR(jerk.limit_violation, 0.1, 1e-15);

  // A negative duration, even one that integrates back to the target.
  const VerifyReport neg = verify({0, 0, 0}, {-1.0 / 6.0, 0.5, -1.0}, lim, {{-1.0, 1.0}});
  EXPECT_EQ(neg.negative_durations, 1u);
  EXPECT_FALSE(ok(neg));

  // Non-finite values.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const VerifyReport bad = verify({0, 0, 0}, {0, 0, 0}, lim, {{nan, 0.0}});
  EXPECT_GT(bad.non_finite, 0u);
  EXPECT_FALSE(ok(bad));
  EXPECT_FALSE(ok(verify({0, 0, 0}, {nan, 0, 0}, lim, {})));
}

TEST(Verifier, LimitToleranceIsRelative) {
  // Cruising just above vmax = 1000: 1e-13 relative passes, 1e-11 relative fails.
  const Limits lim{1000.0, -1000.0, 1.0, -1.0, 1.0};
  const double v_in = 1000.0 * (1 + 1e-13);
  const double v_out = 1000.0 * (1 + 1e-11);
  const VerifyReport in = verify({0, v_in, 0}, {v_in, v_in, 0}, lim, {{1.0, 0.0}});
  EXPECT_TRUE(ok(in)) << failures(in);
  EXPECT_GT(in.limit_violation, 0.0);
  const VerifyReport out = verify({0, v_out, 0}, {v_out, v_out, 0}, lim, {{1.0, 0.0}});
  EXPECT_FALSE(ok(out));
  // The start itself is outside: reported separately too.
  EXPECT_NEAR(out.start_violation, 1e-11, 1e-15);
  EXPECT_EQ(out.violation_segment, -1);
  Tolerances loose;
  loose.limits = 1e-10;
  EXPECT_TRUE(ok(out, loose));
}

TEST(Verifier, EmptySegmentList) {
  const Limits lim{1.0, -1.0, 1.0, -1.0, 1.0};
  const VerifyReport same = verify_segments({1, 0.5, 0}, {1, 0.5, 0}, lim, nullptr, 0);
  EXPECT_TRUE(ok(same)) << failures(same);
  EXPECT_EQ(same.duration, 0.0L);
  EXPECT_FALSE(ok(verify_segments({1, 0.5, 0}, {1, 0.5, 0.1}, lim, nullptr, 0)));
}

TEST(Verifier, ProfileOverloadReadsPhasesAndStart) {
  Profile p;
  const std::vector<Segment> segs = fig2_segments();
  for (std::size_t k = 0; k < kPhases; ++k) {
    p.t[k] = segs[k].t;
    p.j[k] = segs[k].j;
  }
  p.start = {10.0, 0.0, 0.0};
  p.duration = 7.5;                // compared with the segments' sum
  p.limits = ReachedLimits::NONE;  // not read
  const VerifyReport r = verify_segments(p, {15.0, 0.0, 0.0}, kFig2Limits);
  EXPECT_TRUE(ok(r)) << failures(r) << "\n" << describe(r);
  EXPECT_EQ(r.duration, 7.5L);
  EXPECT_NEAR(r.scale_p, 15.0, 1e-14);
  EXPECT_FALSE(ok(verify_segments(p, kFig2Target, kFig2Limits)));
  p.duration = 123.0;
  EXPECT_FALSE(ok(verify_segments(p, {15.0, 0.0, 0.0}, kFig2Limits))) << "a wrong duration";
}

}  // namespace
}  // namespace otgen::testing
