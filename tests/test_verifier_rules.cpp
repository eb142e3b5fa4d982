// The verifier's own rules on hand-built trajectories: the degenerated-start rule (a start
// outside the limits may only keep, and shrink, its own excess), the velocity interface
// (position free, velocity limits ignored), profiles (brake first, duration = segments' sum)
// and the duration-agreement policy.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "otgen/types.hpp"
#include "verifier/verifier.hpp"

using namespace otgen::verify;  // the independent verifier

namespace otgen::testing {
namespace {

// The verifier's degenerated-start rule itself, on hand-built trajectories.
// Limits: |v| <= 1, |a| <= 1, |j| <= 1.
constexpr Limits kUnit{1.0, -1.0, 1.0, -1.0, 1.0};

VerifyReport run(const State& start, const std::vector<Segment>& segs, const Limits& limits,
                 bool* ends_ok = nullptr) {
  // The target is the trajectory's own end state: only the limit checks matter here.
  const VerifyReport first = verify_segments(start, start, limits, segs.data(), segs.size());
  const State end{static_cast<double>(first.final_p), static_cast<double>(first.final_v),
                  static_cast<double>(first.final_a)};
  const VerifyReport r = verify_segments(start, end, limits, segs.data(), segs.size());
  if (ends_ok) *ends_ok = r.scaled_error_p <= 1e-15 && r.scaled_error_v <= 1e-15;
  return r;
}

Tolerances allow() {
  Tolerances tol;
  tol.allow_start_excess = true;
  return tol;
}

TEST(VerifierStartExcess, BrakeFromAboveVmaxIsAccepted) {
  // v0 = 1.5 > vmax: jerk -1 for 1 s brings a to amin = -1 and v exactly back to 1; then
  // jerk +1 for 1 s to a = 0, v = 0.5.
  const State start{0.0, 1.5, 0.0};
  const std::vector<Segment> segs{{1.0, -1.0}, {1.0, 1.0}};
  bool ends_ok = false;
  const VerifyReport r = run(start, segs, kUnit, &ends_ok);
  ASSERT_TRUE(ends_ok);
  EXPECT_FALSE(ok(r)) << "the start's excess is a violation without the option";
  EXPECT_NEAR(r.start_violation, 0.5, 1e-15);
  EXPECT_TRUE(ok(r, allow())) << failures(r, allow()) << "\n" << describe(r);
  ASSERT_EQ(r.checkpoints.size(), 3u);
  EXPECT_NEAR(r.checkpoints[0].committed[0], 0.5, 1e-15);
  EXPECT_NEAR(r.checkpoints[1].committed[0], 0.0, 1e-15);
}

TEST(VerifierStartExcess, UnavoidableOvershootIsAccepted) {
  // v0 = 0.9 inside, but a0 = 0.8 commits the velocity to 0.9 + 0.32 = 1.22 > vmax. Jerk -1
  // until v is back at vmax: 0.9 + 0.8 t - t^2/2 = 1, t = 0.8 + sqrt(0.44); then a = 0.8 - t
  // (about -0.66) is ramped back to zero.
  const double t1 = 0.8 + std::sqrt(0.44);
  const State start{0.0, 0.9, 0.8};
  const std::vector<Segment> segs{{t1, -1.0}, {t1 - 0.8, 1.0}};
  const VerifyReport r = run(start, segs, kUnit);
  EXPECT_EQ(r.start_violation, 0.0);  // the start itself is inside
  EXPECT_FALSE(ok(r));                // the overshoot to 1.22 is a violation without the option
  EXPECT_NEAR(r.limit_violation, 0.22, 1e-14);
  EXPECT_TRUE(ok(r, allow())) << failures(r, allow()) << "\n" << describe(r);
  EXPECT_NEAR(r.checkpoints[0].committed[0], 0.22, 1e-15);
  EXPECT_EQ(r.checkpoints[0].excess[0], 0.0);
  // Braking later than possible: 0.1 s at constant acceleration first raises the committed
  // velocity (0.9 + 0.08 + 0.32 = 1.3): rejected.
  const std::vector<Segment> late{{0.1, 0.0}, {t1, -1.0}, {0.5, 1.0}};
  const VerifyReport l = run(start, late, kUnit);
  EXPECT_FALSE(ok(l, allow())) << describe(l);
  EXPECT_NE(failures(l, allow()).find("grows"), std::string::npos) << failures(l, allow());
  // Braking with less than maximum jerk also overshoots more: rejected.
  const std::vector<Segment> soft{{2.0, -0.5}, {2.0, 0.5}};
  EXPECT_FALSE(ok(run(start, soft, {1.0, -1.0, 1.0, -1.0, 1.0}), allow()));
}

TEST(VerifierStartExcess, GrowingOrReturningExcessIsRejected) {
  const State start{0.0, 1.5, 0.0};
  // Accelerating first: the excess grows.
  const VerifyReport up = run(start, {{0.1, 1.0}, {1.1, -1.0}, {1.0, 1.0}}, kUnit);
  EXPECT_FALSE(ok(up, allow())) << describe(up);
  EXPECT_NE(failures(up, allow()).find("grows"), std::string::npos) << failures(up, allow());
  // Back inside at (v, a) = (1, -1), then out again: jerk +1 for 2 s gives (1, 1) and 0.5 s of
  // constant acceleration 1 reaches v = 1.5.
  const VerifyReport again = run(start, {{1.0, -1.0}, {2.0, 1.0}, {0.5, 0.0}}, kUnit);
  EXPECT_FALSE(ok(again, allow())) << describe(again);
  EXPECT_NE(failures(again, allow()).find("after the state was inside"), std::string::npos)
      << failures(again, allow());
  // Jerk beyond the limit is never accepted.
  const VerifyReport jerk = run(start, {{0.5, -2.0}, {0.5, 2.0}}, kUnit);
  EXPECT_FALSE(ok(jerk, allow()));
}

TEST(VerifierStartExcess, AccelerationAboveAmaxShrinks) {
  // a0 = 1.5 > amax and v0 = -0.5: jerk -1 for 0.5 s to amax, then on to a = 0 where v
  // peaks at -0.5 + 1.125 = 0.625 < vmax.
  const State start{0.0, -0.5, 1.5};
  const VerifyReport r = run(start, {{0.5, -1.0}, {1.0, -1.0}}, kUnit);
  EXPECT_FALSE(ok(r));
  EXPECT_TRUE(ok(r, allow())) << failures(r, allow()) << "\n" << describe(r);
  // Holding the acceleration above amax for 0.5 s commits the velocity to 0.25 + 1.125 > vmax:
  // an excess that the start did not have (the start was inside vmax), so the velocity
  // limit is judged by the ordinary rule, and v does exceed it.
  const VerifyReport hold = run(start, {{0.5, 0.0}, {1.5, -1.0}}, kUnit);
  EXPECT_FALSE(ok(hold, allow())) << describe(hold);
  EXPECT_NE(failures(hold, allow()).find("vmax exceeded"), std::string::npos)
      << failures(hold, allow());
}

TEST(VerifierStartExcess, InsideStartIsTheOrdinaryCheck) {
  // A start inside: the option changes nothing.
  const State start{0.0, 0.0, 0.0};
  const VerifyReport good = run(start, {{1.0, 1.0}, {1.0, -1.0}}, kUnit);
  EXPECT_TRUE(ok(good));
  EXPECT_TRUE(ok(good, allow()));
  const VerifyReport bad = run(start, {{1.0, 1.0}, {1.0, 0.0}, {1.0, -1.0}}, kUnit);  // v = 2
  EXPECT_FALSE(ok(bad));
  EXPECT_FALSE(ok(bad, allow()));
}

TEST(VerifierVelocityInterface, PositionAndVelocityLimitsIgnored) {
  // 0 -> v = 2 (beyond vmax = 1) in 2 + 2 s with a <= 1: fine for the velocity interface.
  const std::vector<Segment> segs{{1.0, 1.0}, {1.0, 0.0}, {1.0, -1.0}};
  const State start{0.0, 0.0, 0.0};
  const State target{123.0, 2.0, 0.0};  // position not reached, and irrelevant
  const VerifyReport r = verify_segments(start, target, kUnit, segs.data(), segs.size());
  Tolerances vel;
  vel.compare_position = false;
  vel.check_velocity_limits = false;
  EXPECT_TRUE(ok(r, vel)) << failures(r, vel) << "\n" << describe(r);
  EXPECT_FALSE(ok(r));
  // The acceleration limit still applies, and so does the final velocity.
  const std::vector<Segment> hard{{1.5, 1.0}, {1.5, -1.0}};
  const State target2{0.0, 2.25, 0.0};
  const VerifyReport h = verify_segments(start, target2, kUnit, hard.data(), hard.size());
  EXPECT_FALSE(ok(h, vel)) << describe(h);
  EXPECT_NE(failures(h, vel).find("amax"), std::string::npos) << failures(h, vel);
  const State wrong_v{0.0, 2.1, 0.0};
  EXPECT_FALSE(ok(verify_segments(start, wrong_v, kUnit, segs.data(), segs.size()), vel));
}

TEST(VerifierProfile, BrakeSegmentsComeFirst) {
  // Brake 1 s at jerk -1 from v0 = 1.5 (back to v = 1, a = -1), then phase 1: jerk +1 for 1 s.
  Profile p;
  p.start = {0.0, 1.5, 0.0};
  p.brake_t = {1.0, 0.0};
  p.brake_j = {-1.0, 0.0};
  p.t[0] = 1.0;
  p.j[0] = 1.0;
  p.duration = 2.0;
  const std::vector<Segment> segs{{1.0, -1.0}, {1.0, 1.0}};
  const VerifyReport direct = run(p.start, segs, kUnit);
  const State end{static_cast<double>(direct.final_p), static_cast<double>(direct.final_v),
                  static_cast<double>(direct.final_a)};
  const VerifyReport r = verify_segments(p, end, kUnit);
  EXPECT_EQ(r.segments, kBrakePhases + kPhases);
  EXPECT_EQ(r.duration, 2.0L);
  EXPECT_TRUE(ok(r, allow())) << failures(r, allow()) << "\n" << describe(r);
  EXPECT_EQ(r.final_p, direct.final_p);
  EXPECT_EQ(r.final_v, direct.final_v);

  // A profile whose duration is not its segments' sum fails.
  p.duration = 2.5;
  const VerifyReport wrong = verify_segments(p, end, kUnit);
  EXPECT_TRUE(wrong.duration_mismatch);
  EXPECT_FALSE(ok(wrong, allow()));
}

TEST(DurationAgreement, OneBillionthOfTheReferenceOrOfOneSecond) {
  EXPECT_TRUE(durations_agree(10.0 + 0.9e-8, 10.0));
  EXPECT_FALSE(durations_agree(10.0 + 2e-8, 10.0));
  EXPECT_TRUE(durations_agree(1e-3 + 1e-9, 1e-3)) << "absolute below one second";
  EXPECT_FALSE(durations_agree(std::nan(""), 1.0));
  EXPECT_DOUBLE_EQ(duration_disagreement(12.0, 10.0), 0.2);
}

}  // namespace
}  // namespace otgen::testing
