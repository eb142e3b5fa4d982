// Problems the opt-in long runs found (OTGEN_LONG_TESTS=1: PropertySync, NumericRange, the
// synchronized Bellman replans), kept in the default suite: each must solve, and every profile
// must pass the independent verifier.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "otgen/otgen.hpp"
#include "support/verified_synchronization.hpp"

namespace otgen::testing {
namespace {

// Step 2 as time synchronization calls it (synchronization.cpp, profile_of_duration): the
// axis' own optimum first, its direction and reached limits ordering the shapes.
Result fixed_duration(const AxisProblem& problem, double duration, Profile& profile) {
  AxisSolution own;
  const Result r = solve_axis(problem, own);
  if (is_error(r)) return r;
  return solve_fixed_duration(problem, duration, profile, own.optimal.direction, -1, nullptr,
                              &own.optimal);
}

// The time-synchronized trajectory of `axes` (`first`), its states at t (`replan.current`) and
// the trajectory planned anew from them (`again`), as a control loop would replan.
struct Replanned {
  InputParameter<kDynamicDOFs> replan;
  Trajectory<kDynamicDOFs> first, again;
};
void plan_and_replan(const std::vector<AxisProblem>& axes, double t, Replanned& out) {
  InputParameter<kDynamicDOFs> input(axes.size());
  for (std::size_t k = 0; k < axes.size(); ++k) {
    input.current[k] = axes[k].start;
    input.target[k] = axes[k].target;
    input.limits[k] = axes[k].limits;
  }
  input.synchronization = Synchronization::Time;
  Generator<kDynamicDOFs> generator(0.001);
  ASSERT_EQ(generator.calculate(input, out.first), Result::Working);
  out.replan = input;
  out.first.at_time(t, out.replan.current);
  ASSERT_EQ(generator.calculate(out.replan, out.again), Result::Working);
}

// A start beyond the velocity envelope only (v0 and a0 inside) meets its moving target directly
// within [2.94, 3.11] s; later arrivals brake first (10.3 s), from 41.8 s on. The braked
// profiles follow the direct ones, so (3.11, 41.8) is inoperative: the other axis' 18.5 s is
// not a synchronization time (it was: ErrorSynchronization, PropertySync long, 2 axes,
// problem 394524).
TEST(LongRunRegressions, StartBeyondEnvelopeHasItsBrakedDurationsToo) {
  const AxisProblem beyond{{-0.79097672894876625, 0.021960007732018436, -0.014280489274362929},
                           {-0.79135273769249537, -0.022264291346425578, -0.015315245729224571},
                           {0.091883385229502526, -0.047221674563196855, 0.0089426270018974543,
                            -0.015315245729224571, 0.0014682091520815529}};
  AxisSolution solution;
  ASSERT_EQ(solve_axis(beyond, solution), Result::Working);
  ASSERT_EQ(solution.valid_count, 3u);
  EXPECT_NEAR(solution.valid[0].duration, 2.9375511263002601, 1e-9);
  EXPECT_NEAR(solution.valid[1].duration, 3.1124773558738221, 1e-9);
  EXPECT_NEAR(solution.valid[2].duration, 41.774266156455674, 1e-8);
  EXPECT_GT(solution.valid[2].brake_duration(), 10.0);
  for (std::size_t i = 0; i < solution.valid_count; ++i) {
    expect_verified(beyond, solution.valid[i]);
  }
  const AxisProblem other{{-0.0019495039873921763, 0.00036583580730396224, -3.9984945254631474e-05},
                          {-0.0020963106521082221, 0.036056111664265061, 0.0014186944288772565},
                          {0.053014422575874645, -0.053014422575874645, 0.010561561963554567,
                           -0.010561561963554567, 0.0015100490482410059}};
  EXPECT_NEAR(synchronized({other, beyond}), 41.774266156455674, 1e-8);
}

// A ramp onto vmin = -2.8e-5 from a start on its envelope: UDDU/ACC0_ACC1_VEL with a clamped
// hold missed vmin by 30 ulps of vf = 0.2 (4.8e-11 of the limit), which the validation took for
// rounding; its neighbour UDDU/ACC1_VEL ends on the limit (NumericRange long, problem 755575
// time-reversed).
TEST(LongRunRegressions, RampOntoASmallVelocityLimitKeepsIt) {
  const AxisProblem problem{{8.5262435727852335, -2.7964234967710719e-05, -0.00031410610171672795},
                            {0, 0.20224494103322371, -0.00014269823139995716},
                            {0.20456728431496388, -2.796423527912885e-05, 0.00037653019826884825,
                             -0.00031444599042756337, 158408.63589770414}};
  AxisSolution solution;
  ASSERT_EQ(solve_axis(problem, solution), Result::Working);
  EXPECT_NEAR(solution.optimal.duration, 2247763.345248261, 1e-3);
  expect_verified(problem, solution.optimal);
}

// A ramp from 0.45 onto vmin = -8e-6 still solves (p470 of issue 8): the rounding it carries is
// that of the velocity reached, which the new rule keeps.
TEST(LongRunRegressions, RampFromALargeVelocityOntoASmallLimitStillSolves) {
  const AxisProblem problem{{73961923.710799515, 0.45203911661456364, 0.008053881509087979},
                            {73961909.493985847, 0.087616407034958405, 0.0037570101223818805},
                            {0.47131427441976448, -7.9854777785330595e-06, 0.0093020766987852825,
                             -0.0093020766987852825, 141.89042363292339}};
  AxisSolution solution;
  ASSERT_EQ(solve_axis(problem, solution), Result::Working);
  EXPECT_NEAR(solution.optimal.duration, 3207509.3119769, 1e-6);
  expect_verified(problem, solution.optimal);
}

// A 34 302 s hold at zero acceleration after a Step-2 ramp: its segments carried 3.1e-16 of
// acceleration, 1.85e-7 of position at the end, beyond the verifier's segment rounding; the
// ramp is now shifted so that the segments hold the level (PropertySync long, 5 axes, problem
// 628489).
TEST(LongRunRegressions, LongHoldAfterARampKeepsItsLevelInTheSegments) {
  const AxisProblem problem{{0, 0.14755233866835904, -0.335089175386315},
                            {0, 0, 0},
                            {0.91796088206251891, -0.91796088206251891, 0.9109448074927291,
                             -0.9109448074927291, 0.068825205679967874}};
  Profile profile;
  ASSERT_EQ(fixed_duration(problem, 34322.344536452634, profile), Result::Working);
  expect_verified(problem, profile);
}

// Replanned 1e-4 T before the end of a synchronized trajectory (T = 60.74 s), inside an axis'
// hold at amin before its last ramp: HOLD_RAMP gives that remainder (the ACC0 template found a
// profile 6.5e-7 s longer, with a pulse, and the other axis had none of that duration:
// ErrorSynchronization; Bellman census --sync, problem 2682).
TEST(LongRunRegressions, RemainderInsideTheLastHoldIsFound) {
  const AxisProblem moving{{0.80670863923084746, 2.6782140491931754, 1.7277782704604501},
                           {0.82300874167863125, 2.6887161743941812, 1.7301231999214872},
                           {4.4392505107613154, -4.4392505107613154, 4.5079200456624093,
                            -2.2756215234596837, 0.38604258071909509}};
  const AxisProblem at_rest{{47.326072302221952, 0.00027660448967857569, -0.052225000283644032},
                            {47.326073039992778, 0, 0},
                            {7.7929253510926992, -7.7929253510926992, 0.061634841273007987,
                             -0.052225000283644032, 33.568942601286558}};
  const double remainder = 0.0060742767201489301;
  AxisSolution solution;
  ASSERT_EQ(solve_axis(at_rest, solution), Result::Working);
  EXPECT_NEAR(solution.optimal.duration, remainder, 1e-9 * 60.74);
  EXPECT_NEAR(synchronized({moving, at_rest}), remainder, 1e-9 * 60.74);
}

// Replanned 1e-7 T before the end, inside a hold at a free level before the last ramp of an
// axis whose target is at rest: from the rounded state a ramp pair is 1.6% faster within the
// positions' resolution, and the exact minimum 8.12e-6 s lies past the remainder; Step 2 takes
// the HOLD_RAMP final piece (ErrorSynchronization before; Bellman census --sync, problem 473,
// axis 6 with the axis whose remainder sets the duration).
TEST(LongRunRegressions, StepTwoTakesTheRemainderAsAFinalPiece) {
  const AxisProblem tiny{{-38.003229522328638, -1.4688103251193247e-08, 0.0029766216200861357},
                         {-38.003229522328681, 0, 0},
                         {19.320075931771957, -13.719021541742167, 23.675350742910556,
                          -23.675350742910556, 490.49965937512337}};
  const double remainder = 7.9687627732027977e-06;
  Profile profile;
  ASSERT_EQ(fixed_duration(tiny, remainder, profile), Result::Working);
  EXPECT_NEAR(profile.duration, remainder, 1e-10);
  expect_verified(tiny, profile);
}

// A start on vmax with its target at the same position and a velocity 3e-15 higher: the
// HOLD_RAMP piece of the wrong direction (its ramp negative, handed to the ramp before it by
// the validation's clamping) held 3.3e-7 for 5.6e-10 s beside a velocity of 1.6 and moved the
// axis 2.1e-9 off its target, which the hold's timing rounding (4e-9 s) forgave; the answer is
// the loop (NumericRange long, problem 421256 and its time reversal).
TEST(LongRunRegressions, FinalPieceOfTheWrongDirectionIsNoProfile) {
  const Limits limits{1.5923115631625653, -0.54521911427977898, 1.7159361829764883e-05,
                      -2.2779158937429586e-06, 12186.782044986789};
  const AxisProblem forward{{-0.76956505169176259, 1.5923115631625622, 8.8335267242355693e-06},
                            {-0.76956505169176259, 1.5923115631625653, -3.3478531897790171e-07},
                            limits};
  const AxisProblem reversed{{-0.76956505169176259, -1.5923115631625653, -3.3478531897790171e-07},
                             {-0.76956505169176259, -1.5923115631625622, 8.8335267242355693e-06},
                             {-limits.vmin, -limits.vmax, limits.amax, limits.amin, limits.jmax}};
  for (const AxisProblem& problem : {forward, reversed}) {
    AxisSolution solution;
    ASSERT_EQ(solve_axis(problem, solution), Result::Working);
    EXPECT_GT(solution.optimal.duration, 1e6);
    expect_verified(problem, solution.optimal);
  }
}

// An axis at 9.5e7 m whose minimum (0.0197 s) is 0.0156 s shorter than the other axis', an
// interval its positions do not resolve at 1.9e-6 m/s, and for which Step 2 has no profile of
// the synchronization time: it arrived early and moved on with its target's acceleration of
// -8e-6 m/s^2, 8% of its target velocity off at the end (NumericRange long, problem 140171).
// It now waits at zero acceleration where it starts (synchronization.cpp, lengthen_at_rest):
// of the trajectory's duration and verified.
TEST(LongRunRegressions, EarlyAxisTowardAnAcceleratingTargetWaitsAtRest) {
  const AxisProblem slowest{{4186178.1407029317, 2.9260130548581153e-06, -0.015350562210354924},
                            {4186178.140703103, -4.1190797825106768e-06, 0.00086309465049764957},
                            {5.131708698996826e-06, -4.1191680435189446e-06, 0.00086426492526896789,
                             -0.006148477124654792, 4220.0536246998226}};
  const AxisProblem early{{-94604878.146265939, -1.8900766187469886e-06, 0},
                          {-94604878.146265939, -1.5334952863517892e-06, -8.0099169711094468e-06},
                          {4.0702214216257118e-06, -1.8900766187469886e-06, 1.809065954967059e-05,
                           -1.7165129052162019e-05, 14.951175933052493}};
  std::vector<double> minima;
  EXPECT_NEAR(synchronized({slowest, early}, &minima), 0.035316167956896037, 1e-12);
  ASSERT_EQ(minima.size(), 2u);
  EXPECT_NEAR(minima[1], 0.019712662120661712, 1e-12);
}

// A velocity axis synchronized with a position axis whose start acceleration is a residual of
// -2.8e-15 m/s^2 before a ramp: the slowest axis' minimum was taken as unresolved by a hold's
// timing at that acceleration (28 s at 88 m/s), and the velocity axis, with no profile of the
// synchronization time, arrived 1.46 s early and went on at -257 m/s^2, 375 m/s past its target
// velocity (ClosedLoop long, measured loop 13591, cycle 6: the plan before and the one after
// took 3.52 and 3.46 s). Only holds of the slowest axis' optimum count (synchronization.cpp,
// minimum_resolution).
TEST(LongRunRegressions, ResidualStartAccelerationIsNoHoldToResolve) {
  AxisProblem position{{-1.5464529566679452, -10.741974456352192, -2.7820090622258233e-15},
                       {0.016381626718552224, 87.809638096299409, 87.366745011492185},
                       {302.77384380582811, -520.55401262709927, 125.88485851560053,
                        -94.003906528318794, 2356.2471445995798}};
  AxisProblem velocity{{1.5707518867469044, -39.067826183395852, -310.55111598265273},
                       {1.5707518867469044, -94.969556368254899, -256.98823798316812},
                       {117.46311308564169, -117.46311308564169, 555.23332642410196,
                        -699.12148615576984, 309.31765976544943}};
  velocity.interface = Interface::Velocity;
  const AxisProblem at_rest{{-12.424666396435352, -24.550028572003242, 241.41345006978821},
                            {-14.0890417732338, 0, 0},
                            {78.155737799784077, -78.155737799784077, 1308.7564205014746,
                             -1308.7564205014746, 1186.973239229972}};
  EXPECT_NEAR(synchronized({position, velocity, at_rest}), 3.4699292009623091, 1e-9);
}

// The slowest axis at 8.5e6 m cruises at 1.6e-5 m/s toward a target at 8.1e-11 m/s: its minimum
// was taken as unresolved by two ulps of its position at the target's speed (46 s), and an axis
// that cannot slow down in the 0.0346 s synchronization time (it needs 25 s to lose 2e-4 m/s)
// arrived 0.0173 s early and went on past its target by its whole displacement (NumericRange
// long, problem 293107). The slowest cruise of the optimum is the speed that counts
// (synchronization.cpp, minimum_resolution): the axes synchronize at 772 s, all on their targets.
TEST(LongRunRegressions, SlowTargetAfterACruiseResolvesByTheCruise) {
  const AxisProblem at_rest{{439893.06118300837, 2.8670332988780032e-318, 2.9108915062593307e-318},
                            {439893.06118300837, 0, 0},
                            {79.493512283747535, -178.64398937211354, 25.39546743487934,
                             -4.960728319523243, 22.920099385727408}};
  const AxisProblem rigid{{0, 0.00039500641835139302, 5.4472560642955421e-07},
                          {6.8580108418693413e-06, 0.00039500640415947471, -4.9346238693986885e-06},
                          {0.00039500641852646364, -0.00011853830945760663, 1.7622654824447516e-06,
                           -7.8862372315725858e-06, 0.84744662989733655}};
  const AxisProblem slowest{{-8472975.5696750786, 1.5943563935088483e-05, 0},
                            {-8472975.5696750823, 8.0864157792816177e-11, -0.0065508936668479852},
                            {1.6796231338041659e-05, -3.5716313545590869e-06, 62602.476324452633,
                             -387419.26189786883, 2.2179995926622369}};
  EXPECT_NEAR(synchronized({at_rest, rigid, slowest}), 772.24316147309378, 1e-6);
}

// Replanned a cycle before the end of a 9e6 s trajectory: the axis at 2e8 m holds at the
// target's acceleration of 1.2e-7 m/s^2 for its last 0.001 s, a valid profile 2.8e-10 s longer
// than the other axis' minimum, which Step 2 did not find (its positions do not resolve the
// motion). It arrived 0.001 s early by its 1.9e-7 s profile and went on 2e-5 of its velocity
// off its target; the hold shortened to the synchronization time validates
// (stretched_profile.hpp). (NumericRange, problem 445.)
TEST(LongRunRegressions, LostRemainderIsItsNeighbourStretched) {
  const AxisProblem holding{{196442922.67728934, 5.7903248324067068e-06, 1.2081829846281725e-07},
                            {196442922.67728934, 5.7904456507249737e-06, 1.2081829846281728e-07},
                            {0.047441640966083047, -0.017743858945743526, 0.00078167270188861436,
                             -0.00038843719212545784, 19395.500228271609}};
  const AxisProblem cruising{{38078225.607763022, 4.8384001351087944, 0},
                             {38078225.612601422, 4.8384001349936554, -8.4348649985300215e-05},
                             {4.8384001351087944, -9.0008760279157833, 3.7914358438863358e-05,
                              -0.00037550728710917576, 30.895996284140928}};
  EXPECT_NEAR(synchronized({holding, cruising}), 0.00099999988714307678, 1e-15);
}

// The same a cycle before the end of a 7.3e5 s trajectory: an axis at rest in its target's
// position, 3.6e-13 m/s and -5e-19 m/s^2 off rest, waits 3e-4 s before the 7e-4 s ramps onto its
// target at 5.4e-7 m/s^2. Early, it arrived 0.8% of its velocity off; it now waits where it starts
// (a hold in the brake's place, validated). (NumericRange, problem 10967.)
TEST(LongRunRegressions, ResidualMotionWaitsBeforeItsFinalRamps) {
  const AxisProblem first{{-48844.717175684025, -0.0049122967698411041, 9.8245930730390771},
                          {-48844.717177321458, 0, 0},
                          {0.2091192322276931, -0.30014520369463604, 4016.4689653203213,
                           -477.78888399255879, 9824.5926063959687}};
  const AxisProblem fast{{-19992725.161933094, 1325.5816428049764, -0.0096967710921856895},
                         {-19992723.836351395, 1325.5816331081951, -0.0096967904645221866},
                         {1328.0084893057465, -6810.137657780574, 0.0042333755824536315,
                          -0.014958800101555743, 1.9372335577139038e-05}};
  const AxisProblem stopping{{421.61807022130074, 0.02586371320542924, -51.727423953937681},
                             {421.61807884253886, 0, 0},
                             {4430.5841109539124, -17758.507113409127, 25340.106449107992,
                              -24996.090765602337, 51727.421497017}};
  const AxisProblem waiting{{-129248.37256625011, -3.6391012270769737e-13, -5.0022569922209058e-19},
                            {-129248.37256625011, 1.9047908099092829e-08, 5.3820718265382039e-07},
                            {1.1910329151900943e-06, -1.0150770932909222e-06,
                             4.0468279483776135e-05, -1.5460601387833688e-05, 0.17685036505840301}};
  EXPECT_NEAR(synchronized({first, fast, stopping, waiting}), 0.0010000000475443025, 1e-15);
}

// A cycle before the end of 3572 s: the axis at 1e7 m holds at 1.7e-9 m/s^2 before its final
// ramp onto -0.0163 m/s^2, a remainder that moves 1.5 ulps of its position. No Step-1 profile
// neighbours it, and Step 2 with the position equation had none: the axis arrived 1e-4 s early,
// 50% of its velocity's swing off its target. Step 2 of the velocity interface gives it, and
// it validates as a position profile (synchronization.cpp, unresolved_position_profile).
// (NumericRange, problem 268.)
TEST(LongRunRegressions, UnresolvedPositionTakesTheVelocityInterfacesProfile) {
  const AxisProblem stopping{{953.34383269497698, -5.64907552384097e-07, 0.0011298151045380203},
                             {953.34383269478872, 0, 0},
                             {0.85865884135732462, -0.56656430103142641, 0.0028211666067003882,
                              -0.00030739607754888619, 1.1298151043078466}};
  const AxisProblem at_rest{{-0.011464325347528951, 0, 0},
                            {-0.011464325347528951, 0, 0},
                            {0.00016568189960309608, -0.00050894648576441971, 755.50499314341425,
                             -217.43497502548738, 85.530425797012526}};
  const AxisProblem holding{{-9960130.9009321649, 3.0175485452350717e-06, 1.7067165975826011e-09},
                            {-9960130.900932163, 6.4131318219205409e-11, -0.016302029380571372},
                            {6.9413266290446029e-06, -3.0792953797027381e-06, 3306.6881789900171,
                             -2694.8962571543188, 51.57627723387187}};
  const AxisProblem landing{{-0.098699270220865984, 0.83065925799961648, 0.00012047025771755447},
                            {-0.097868610922540386, 0.83065931823474537, 0},
                            {0.83065931823474537, -0.34191268091367777, 0.0016792860843911487,
                             -0.0026387521391785631, 0.12047025769301145}};
  EXPECT_NEAR(synchronized({stopping, at_rest, holding, landing}), 0.0010000000002037268, 1e-15);
}

// The velocity interface's Step 2 gave the axis on vmin at 7.2e6 m a ramp onto -8e-17 m/s^2
// and a cruise of 4.66 s that moved it 9.2 m off its target, which the validation took for the
// timing of a hold at that acceleration (candidate.cpp: a hold shorter than its timing's
// rounding forgives nothing). The axes synchronize at 24086 s, all on their targets.
// (NumericRange, problem 18807.)
TEST(LongRunRegressions, HoldAtAResidualAccelerationForgivesNoCruise) {
  const AxisProblem stopping{{0, -0.0017415330624008156, -0.86623867516725672},
                             {-0.0066468515543558586, 0, 0},
                             {0.0075450381256902763, -0.0017444572670304746, 1.0527131538808661,
                              -0.92142436360814195, 60978.513768074532}};
  const AxisProblem moving{{0.32159263489301831, 0, 0},
                           {3.6835550835898339, 0, 0},
                           {1.9937663345269092, -0.7503732507326063, 124.71859874287543,
                            -540.90492459144718, 1.06281515542923}};
  const AxisProblem at_rest{{-343231012.94060475, 2.216630460723211e-318, 0},
                            {-343231012.94060475, 0, 0},
                            {2.4552537009143096, -0.66626113260014497, 0.00010275790953798195,
                             -0.00026402644792701183, 78987.266458607031}};
  const AxisProblem on_vmin{{7202946.4631215688, -1.9768079575553488, -7.8214395794869379e-06},
                            {7202946.4631215688, -1.9768079575553545, 0},
                            {4.4931904582716049, -1.9768079575553545, 0.00024114255087948679,
                             -0.00051407598330218351, 5237.1717955905697}};
  EXPECT_NEAR(synchronized({stopping, moving, at_rest, on_vmin}), 24086.070342421954, 1e-5);
}

// At 8.5e5 m/s, a cycle before the end of a 1.46e6 s trajectory: the slowest axis holds at
// amin = -5.1 m/s^2 for 9.4e-4 s and ramps onto its target. The hold's duration is a difference
// of velocities over that acceleration, so an ulp of the velocity moves it by 2.3e-11 s, and it
// missed the target by 2e-5 m, which the validation forgave as that timing's rounding and the
// independent verifier does not (1e-9 of the 852 m travelled). A Newton step on the hold meets
// it (candidate.cpp, refine_hold_timing). (NumericRange, problem 18, its replans verified.)
TEST(LongRunRegressions, HoldTimedByAVelocityDifferenceIsRefinedOnThePosition) {
  const AxisProblem fast{
      {852.15972925530809, -852159.79293725197, -5.1123506908948881},
      {-7.5065146510976205e-06, -852159.797912915, -0.25810615161514416},
      {476962.02123034734, -1000000, 2.074805493768491, -5.1123506908948881, 86195.619934023751}};
  const AxisProblem stopping{{1.0111646723436456e-06, -0.00011750362883272065, 0},
                             {9.146010742726242e-07, 0, 0},
                             {21.146015206595177, -166.30184969954669, 1.4339699725297648,
                              -6.100769851290968, 3699.9814121034838}};
  const AxisProblem cruising{
      {1.6006806516998415e-05, -0.016006776049209217, -5.8714817781505272e-08},
      {3.154158470754069e-11, -0.016006776107924031, 0},
      {0.024595211949671833, -0.042739416447701267, 90731.642861530869, -117408.14699859066,
       6836.4651713991661}};
  // (The remainder of the trajectory the state was sampled from lasts 0.00099999993108212948 s;
  // the unrefined hold ended 2.3e-11 s before it.)
  EXPECT_NEAR(synchronized({fast, stopping, cruising}), 0.00099999993108212948, 1e-15);
}

// The slowest axis at 1.2e8 m accelerates, holds and ramps onto a target at -1.4e-9 m/s in
// 4.95 s, without a cruise: its minimum's estimated resolution took that end speed (21 s for
// two ulps of its position), and the other axis, cruising onto vmin toward its target with no
// profile between 1e-4 s and 51 s, arrived 4.95 s early and went on 0.19 m past its target. An
// arrival that would leave a moving target counts only what the slowest minimum measurably
// leaves unresolved (synchronization.cpp, EarlyArrival::unresolved_leaving): the axes
// synchronize at 51 s. (NumericRange long, problem 608640.)
TEST(LongRunRegressions, EarlyArrivalOffTheTargetNeedsAMeasuredResolution) {
  const AxisProblem slowest{
      {-116940777.91729207, 0, 0},
      {-116940777.917283, -1.3885256700451408e-09, 2.7446473911874152e-11},
      {0.00014218756808366344, -0.00014086945391128455, 2.0242055158130557e-06,
       -1.1735098450880896e-06, 0.00058325766536525389}};
  const AxisProblem onto_vmin{
      {0.00028698985443052522, -0.038154658634422509, -0.0011888368241463375},
      {0.00028314976229914119, -0.038154658706892525, 0},
      {2599.606251154752, -0.038154658706892525, 5275.0264204426621, -0.0014950794431955665,
       9751.1553881493564}};
  EXPECT_NEAR(synchronized({slowest, onto_vmin}), 51.045804073715082, 1e-7);
}

// A state sampled a cycle before the end of a synchronized profile at 3.5e6 m, 318 ulps behind
// its target: the interval of its Step-1 profiles that held the remainder of 0.001 s ends
// 4.9e-7 s before it, an artifact of the rounded positions (moved 0.2 ulps further back, Step 2
// has the remainder). Step 2 of the displacement moved by half the positions' resolution finds
// it (synchronization.cpp, shifted_target_profile; it went a long way round, 12.7 s; NumericRange
// long, problem 195534).
TEST(LongRunRegressions, RemainderInAnIntervalOfRoundedPositionsIsFound) {
  const AxisProblem behind{{3456580.5969499517, 0.00011691639457466399, 2.0569444015644892e-05},
                           {3456580.5969500998, 0.00018530280374432515, 0.012200124230718395},
                           {0.00033575355679562604, -0.00070573345482883741, 0.078200711040630796,
                            -0.071515050067807062, 1360.8971158982476}};
  const AxisProblem onto_vmax{{-4.0894528875321319, 4089.6417270293509, 43.377251012677782},
                              {0.0002032985786230844, 4089.6634156548571, 0},
                              {4089.6634156548571, -879.23889329747874, 1317.8619722913284,
                               -374676.18273087603, 43377.251012701825}};
  const AxisProblem onto_vmin{
      {2.8152552730309958e-08, -3.6931180266676155e-05, -0.0002945244793867027},
      {-8.925889776000264e-09, -3.7225700613794834e-05, 0},
      {2.2719905098142942e-05, -3.7225700613794834e-05, 4.5900684083590858e-05,
       -0.0002945244793867027, 10496.012345045001}};
  // (Its replans are not checked: the trajectory lasts a cycle, a loop replans none of its
  // states. From its state 1e-4 s in, Step 2 of the moved displacement has no profile of the
  // 9e-4 s left: the resolved positions leave the shapes a hole there.)
  EXPECT_NEAR(synchronized({behind, onto_vmax, onto_vmin}, nullptr, Replans::Unchecked), 0.001,
              1e-12);
}

// ... and where that move does not reach it either (a hold of 0.944 ms at the start's
// acceleration, 49 ulps of 2.6e6 m from the target), the velocity interface's Step 2 with all
// its resorts, its profile revalidated as one of the position (unresolved_position_profile; it
// took 5.13 s).
TEST(LongRunRegressions, RemainderOfAFewUlpsIsFoundByTheVelocityInterface) {
  const AxisProblem hold{{2571301.1654188097, -2.0391584217062851e-05, -7.789865502329695e-06},
                         {2571301.1654187869, -0.00015227226604970552, -4.2448144320571917},
                         {2.0399613975435704e-05, -0.0029458334416397804, 9.9446100558788638e-06,
                          -393.06208068315465, 84871.834501727368}};
  const AxisProblem other{{-0.030127310516394265, 30.167363999990368, -79.875497094384812},
                          {2.5879658540960418e-08, 30.087218936694711, -80.414629496873573},
                          {48.107214728326831, -64.261931689932297, 17.079570402427535,
                           -106.64420203878744, 539.13240248858278}};
  EXPECT_NEAR(synchronized({hold, other}), 0.001, 1e-12);
}

// Step 2 of the displacement moved by half the positions' resolution is solved relative to the
// start (shifted_target_profile), and the profile revalidated from the problem's own start took
// the relative one's: at p = -5.4e8 m the trajectory began at 0 (a wrong ok, 5.4e8 m off its
// target; Generator::calculate now also refuses a profile that does not start at its axis'
// state). (NumericRange long, problem 1017942.)
TEST(LongRunRegressions, ShiftedTargetProfileStartsAtTheAxisState) {
  const AxisProblem a{{-1.1012288669676563e-07, 0, 0},
                      {-5.2615051699764727e-07, 1.4801316292658458e-06, 0},
                      {9.6342038822634323e-05, -3.5194490003457794e-05, 146.92136389862333,
                       -34.766314453040025, 0.00080951855928652113}};
  const AxisProblem b{{-222360.23041233688, -4.9110125196619906e-321, 0},
                      {-222360.23041233688, 0, 0},
                      {0.066760361749232111, -0.016153376611507172, 0.12692060123708118,
                       -0.029154941671594083, 0.083975547692133543}};
  const AxisProblem c{{-541555136.14484453, -9.9999999999999995e-07, 0},
                      {-541555136.14484441, 3.1523416350751761e-10, -2.1602024607201532e-09},
                      {1.6751586936642761e-06, -9.9999999999999995e-07, 7.7460409744340271e-06,
                       -2.0439238642652923e-05, 0.34436494678300494}};
  EXPECT_NEAR(synchronized({a, b, c}), 0.29320000563622856, 1e-12);
}

// A brake ramps from 2231 m/s^2 onto amin = -4.3e-6 m/s^2 and holds it for 7.1e5 s: sampled in
// that hold, the state's acceleration was a + j t after the ramp, 2.7e-8 of amin beyond it, and
// the replan braked again (1,473,033.017 s for 1,473,033.049). The hold is measured back from
// the brake's end, which the brake put on the limit (Profile::brake_second_start; NumericRange
// long, problem 318306).
TEST(LongRunRegressions, BrakeHoldKeepsItsLimit) {
  const AxisProblem a{{-1.6267409681578735, 1.861324714346285, -350.96544586595076},
                      {-2.7735118099066725, -4.0098223125100496, 24.938708823450668},
                      {7.8073721691243403, -11.456615030865965, 44.800236948060025,
                       -366.85117215178457, 5066.5271331606718}};
  const AxisProblem b{{0, -0.00015462636858715951, -0.4882797296863523},
                      {5.8769435083169826e-08, -0.013432452097797158, 0},
                      {0.0034385760750460259, -0.027485045586486682, 2226.1842175287006,
                       -6209.9622948950664, 54.137338448353546}};
  const AxisProblem c{{-4980.9335409219584, 0, 0},
                      {-4980.9338816987793, 0.00032099167777814184, -0.025418481915999158},
                      {0.0036251814413765958, -0.0037236937770156442, 0.035286029800417527,
                       -0.1521537474313541, 0.33218728664023778}};
  const AxisProblem d{{-2179800.2043408458, 1.4300591620500853, 2231.0978483952667},
                      {-2179800.2104265438, 0, 0},
                      {1.5839349766833155, -5.2224356050734251, 5101.9933235331901,
                       -4.2714704007353464e-06, 777791.90843893553}};
  EXPECT_NEAR(synchronized({a, b, c, d}), 2167878.2051613024, 1e-6);
  const double t = 694845.15663710341;
  Replanned r;
  plan_and_replan({a, b, c, d}, t, r);
  EXPECT_EQ(r.replan.current[3].a, d.limits.amin);
  EXPECT_NEAR(r.again.duration(), r.first.duration() - t, 1e-9 * r.first.duration());
}

// The velocity axis of ClosedLoop.MeasuredThreeAxes long, loop 16995 (the two tests below).
const AxisProblem kAcceleratingVelocityAxis{
    {-0.92777943260096585, -0.29665951981467131, 1.0948382825754968},
    {-0.92777943260096585, -0.19560930456950021, 0.80230178520588957},
    {0.73550231872502436, -0.51677716856617484, 2.2234950166121785, -1.9484090593194923,
     7.6969430414702904},
    Interface::Velocity};

// A velocity axis accelerating toward a target that accelerates too (a0 = 1.09, af = 0.80 m/s^2,
// from -0.297 to -0.196 m/s): besides its optimum (a ramp up to a peak of 1.30 and down,
// 0.0922 s) it meets the target by a ramp down to a low of +0.379 and up again (0.148 s) or to
// -0.379 and up (0.345 s). The velocity interface's Step 1 had only the positive root of the
// peak, which in the Down direction is the long profile: (0.0922, 0.345) looked inoperative.
// A loop that followed the 0.148 s profile, synchronized with two position axes, got
// ErrorSynchronization once Step 2 no longer searched every pass at the slowest minimum inside
// that interval (ClosedLoop.MeasuredThreeAxes long, loop 16995). The ramp to a negative peak is
// derived now (UD NONE_NEGATIVE_PEAK, Down: the ramp down to the positive low).
TEST(LongRunRegressions, VelocityAxisRampsDownToAPositiveLowToo) {
  const AxisProblem& v = kAcceleratingVelocityAxis;
  AxisSolution solution;
  ASSERT_EQ(solve_axis(v, solution), Result::Working);
  ASSERT_EQ(solution.valid_count, 3u);
  // The ramp down to the low and up: (a0 - low) / j + (af - low) / j, the low from the velocity
  // change, (a0^2 + af^2) / 2 - low^2 = j (vf - v0).
  const double j = v.limits.jmax, a0 = v.start.a, af = v.target.a;
  const double low = std::sqrt((a0 * a0 + af * af) / 2 - j * (v.target.v - v.start.v));
  const Profile& down = solution.valid[1];
  EXPECT_EQ(down.direction, Direction::Down);
  EXPECT_NEAR(down.duration, (a0 - low + af - low) / j, 1e-12);
  EXPECT_NEAR(down.final_state().v, v.target.v, 1e-12);
  EXPECT_NEAR(down.final_state().a, v.target.a, 1e-12);
  // Synchronized with a position axis whose minimum (0.129 s) lies between the optimum and it.
  const AxisProblem p{{-0.54267780063019011, 0.00082130901349861455, -0.026673699948066114},
                      {-0.54272, 0, 0},
                      {2.2550467704482484, -1.9839893314648458, 2.1731090211642443,
                       -1.6266335689923639, 0.88986797831890774}};
  EXPECT_NEAR(synchronized({p, v}), 0.12912698220152782, 1e-9);
}

// A start beyond the velocity envelope (v0 = 0.025, a0 = 2.43 m/s^2: ramped to zero acceleration
// it would pass vmax = 0.494) in the last ramp onto a target that accelerates (af = 3.28 at
// vf = 0.448): its only direct profile is that lone ramp, 0.148 s, a point of its own. The braked
// profiles (from 1.90 s on) were not appended because the direct count was odd, so every duration
// after 0.148 s looked reachable, and a synchronization at the velocity axis' 0.345 s got
// ErrorSynchronization (no shape has a profile from 0.2 to 1 s). The point now counts as [T, T].
TEST(LongRunRegressions, LoneRampBeforeTheEnvelopesEdgeIsAPointOfItsOwn) {
  const AxisProblem a{{-0.54267780063019011, 0.00082130901349861455, -0.026673699948066114},
                      {-0.54275398430851451, 0, 0},
                      {2.2550467704482484, -1.9839893314648458, 2.1731090211642443,
                       -1.6266335689923639, 0.88986797831890774}};
  const AxisProblem ramp{{-0.058849941027864366, 0.025024213420121337, 2.4255062842878945},
                         {-0.025421581274010806, 0.44756462010987452, 3.2811594165634315},
                         {0.49356276003273847, -0.49356276003273847, 10.269829816127711,
                          -10.269829816127711, 5.7780585057372447}};
  const AxisProblem& v = kAcceleratingVelocityAxis;
  AxisSolution solution;
  ASSERT_EQ(solve_axis(ramp, solution), Result::Working);
  ASSERT_EQ(solution.valid_count, 3u);
  EXPECT_EQ(solution.valid[0].duration, solution.valid[1].duration);
  // The lone ramp at jmax from a0 to af.
  EXPECT_NEAR(solution.valid[0].duration, (ramp.target.a - ramp.start.a) / ramp.limits.jmax, 1e-12);
  EXPECT_GT(solution.valid[2].brake_duration(), 0.0);
  EXPECT_NEAR(synchronized({a, ramp, v}), solution.valid[2].duration, 1e-9);
}

// One axis on its target at vmax = 0.022 m/s, the other 2 ulps from its target at rest (3.3e-24 m
// at 7.5e-9 m): that motion took 1.2e-7 s, and the first axis, which has no profile of that
// duration but the long way round, arrived early and left its target by 2.7e-9 m. Both are on
// their targets to the rounding of their positions: no axis moves (synchronization.cpp,
// on_target_to_rounding; NumericRange synchronized long, problem 616889).
TEST(LongRunRegressions, EveryAxisOnItsTargetToRoundingIsNoMotion) {
  const AxisProblem on_target =
      position_axis({-1.0083341902631579e-11, 0.02162945236430976, 0},
                    {-1.0083341902631579e-11, 0.02162945236430976, 0},
                    {0.02162945236430976, -0.044937396853145455, 1.1615017298421644,
                     -5.7262258605911995, 2.6860982719257556});
  const AxisProblem two_ulps_off =
      position_axis({7.4802221836621203e-09, 0, 0}, {7.4802221836621236e-09, 0, 0},
                    {0.44976254713834668, -0.052495289568924158, 717.13697525869122,
                     -0.19884341960082327, 0.056741348323166879});
  std::vector<double> minima;
  EXPECT_EQ(synchronized({on_target, two_ulps_off}, &minima), 0.0);
  EXPECT_GT(minima[1], 1e-7);  // (alone it moves)
}

}  // namespace
}  // namespace otgen::testing
