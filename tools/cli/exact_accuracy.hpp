// otgen against the exact reference of a reference set (tests/data/exact/NAME.exact.csv,
// exact_reference_file.hpp): duration and final-state errors in ulps, and the problems where
// otgen's duration is not the exact minimum. Part of `otgen report`'s accuracy.md.
#pragma once

#include <cstddef>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "exact_reference_file.hpp"
#include "problem_file.hpp"

namespace otgen::cli {

// The magnitudes m_p, m_v, m_a a profile's final-state errors are measured in ulps of: the
// largest |x| at the start, the target, every boundary state and the extrema inside the
// phases (a hold that reverses the velocity goes far from both its ends).
struct MotionMagnitudes {
  double p = 0, v = 0, a = 0;
};
MotionMagnitudes motion_magnitudes(const AxisProblem& problem, const Profile& profile);
double ulp(double x);

// otgen's duration T is the exact minimum T* when |T - T*| <= this * T*: the tolerance of
// the exact-reference test (tests/exact/test_exact_reference.cpp).
inline constexpr double kExactDurationTolerance = 1e-12;

struct ExactAccuracy {
  std::string name;
  std::size_t problems = 0;
  std::size_t exact_unsolved = 0;  // rows whose status is not ok (e.g. start_outside)
  std::size_t otgen_errors = 0;    // otgen returned an error where the reference has a profile
  std::size_t compared = 0;

  // Over the compared problems. Duration error: |T - T*| / ulp(T*). Final-state error of
  // quantity x (p, v, a), for the profile as it is sampled (Profile::at_time advances each
  // phase from its boundary state): the larger of |boundary[7].x - x_target| and the worst
  // jump |x_k(t_k) - boundary[k+1].x| (phase k integrated in long double from boundary[k];
  // the brake from the start), over ulp(m_x), m_x of motion_magnitudes: the spacing of the
  // doubles the motion passes through. The target's
  // position only for the position interface. (Same definition as the exact-reference test,
  // tests/exact/runtime_profile_check.hpp, there in rationals.)
  double worst_duration_ulps = 0;
  double p99_duration_ulps = 0;
  std::string worst_duration_id;
  double worst_p_ulps = 0, worst_v_ulps = 0, worst_a_ulps = 0;
  std::string worst_final_id;
  std::size_t not_fastest = 0;  // T > T* (1 + kExactDurationTolerance)
  std::size_t faster = 0;       // T < T* (1 - kExactDurationTolerance): not exactly valid
  std::vector<std::string> not_fastest_ids;  // the first few of either kind
};

// Solves the set (untimed) and compares. Throws CliError if the exact file does not list
// the same problem ids in the same order.
ExactAccuracy evaluate_exact_set(const std::string& name, const std::vector<Problem>& problems,
                                 const std::vector<ExactReference>& exact,
                                 const std::string& exact_source);

void write_exact_accuracy_markdown(std::ostream& os, std::span<const ExactAccuracy> sets,
                                   const std::string& exact_source);

}  // namespace otgen::cli
