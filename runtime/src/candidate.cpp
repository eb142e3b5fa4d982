#include "candidate.hpp"

#include <algorithm>
#include <cmath>

#include "tolerances.hpp"

namespace otgen::detail {

bool validate_candidate(const generated::CaseInput& in, const std::array<int, 7>& jerk_signs,
                        generated::Durations& t, double& duration) noexcept {
  double total = 0.0;
  for (double tk : t) {
    if (!(std::abs(tk) < 1e300)) return false;  // NaN or infinite
    total += std::abs(tk);
  }
  const double negative_floor = -tolerance::kNegativeDuration * std::max(1.0, total);
  for (double& tk : t) {
    if (tk < negative_floor) return false;
    tk = std::max(tk, 0.0);
  }

  const double v_hi = in.vMax * (1 + tolerance::kLimit), v_lo = in.vMin * (1 + tolerance::kLimit);
  const double a_hi = in.aMax * (1 + tolerance::kLimit), a_lo = in.aMin * (1 + tolerance::kLimit);
  double p = 0.0, v = in.v0, a = in.a0;
  double path = 0.0, v_peak = std::max(std::abs(in.v0), std::abs(in.vf));
  duration = 0.0;
  for (std::size_t k = 0; k < 7; ++k) {
    const double h = t[k];
    if (h == 0.0) continue;
    const double j = jerk_signs[k];
    const double v_start = v;
    // Interior extremum of v where the acceleration crosses zero inside the phase.
    if (j != 0.0 && a * (a + j * h) < 0.0) {
      const double v_ext = v - a * a / (2 * j);
      if (v_ext > v_hi || v_ext < v_lo) return false;
      v_peak = std::max(v_peak, std::abs(v_ext));
    }
    p += h * (v + h * (a / 2 + h * j / 6));
    v += h * (a + h * j / 2);
    a += h * j;
    duration += h;
    if (v > v_hi || v < v_lo || a > a_hi || a < a_lo) return false;
    v_peak = std::max(v_peak, std::abs(v));
    path += h * std::max(std::abs(v_start), std::abs(v));
  }
  const double p_scale = std::max({1.0, std::abs(in.dp), path});
  const double v_scale = std::max(1.0, v_peak);
  return std::abs(p - in.dp) <= tolerance::kFinalPosition * p_scale &&
         std::abs(v - in.vf) <= tolerance::kFinalVelocity * v_scale &&
         std::abs(a - in.af) <= tolerance::kFinalAcceleration;
}

}  // namespace otgen::detail
