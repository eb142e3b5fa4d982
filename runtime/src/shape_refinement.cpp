#include "shape_refinement.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace otgen::detail {

namespace {

// kPhases as an int; also the most unknowns (durations) and equations of a shape.
constexpr int kPhaseCount = static_cast<int>(kPhases);
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kPhaseCount,
                             kPhaseCount>;
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kPhaseCount, 1>;

using generated::PhaseShape;

// The level a ramp must end on; false when its end is free.
bool ramp_end_level(const generated::CaseInput& in, const generated::CaseInfo& info, int ramp,
                    int last_ramp, double& level) noexcept {
  if (ramp == last_ramp) {
    level = in.af;  // a hold after the last ramp keeps the target acceleration
    return true;
  }
  const auto& shape = info.shape;
  int next = ramp + 1;
  while (next < kPhaseCount && shape[next] == PhaseShape::None) ++next;
  if (next >= kPhaseCount || shape[next] == PhaseShape::Ramp ||
      shape[next] == PhaseShape::FreeHold) {
    return false;
  }
  level = shape[next] == PhaseShape::ZeroHold ? 0.0 : info.jerk_signs[ramp] > 0 ? in.aMax : in.aMin;
  return true;
}

}  // namespace

bool refine_on_shape(const generated::CaseInput& in, const generated::CaseInfo& info,
                     generated::Durations& t, Interface interface) noexcept {
  const int equations = interface == Interface::Position ? 3 : 2;
  if (!info.has_shape) return false;
  const auto& shape = info.shape;
  const auto& jerk_signs = info.jerk_signs;
  int phases[kPhaseCount], n = 0, last_ramp = -1;
  for (int k = 0; k < kPhaseCount; ++k) {
    if (shape[k] == PhaseShape::None) continue;
    phases[n++] = k;
    if (shape[k] == PhaseShape::Ramp) last_ramp = k;
  }
  // Equations: every ramp end on a level, then duration, velocity and (position interface)
  // position.
  int constrained[kPhaseCount], levels = 0;
  double target[kPhaseCount];
  for (int i = 0; i < n; ++i) {
    const int k = phases[i];
    if (shape[k] == PhaseShape::Ramp && ramp_end_level(in, info, k, last_ramp, target[levels])) {
      constrained[levels++] = i;
    }
  }
  if (levels + equations != n) return false;

  Matrix jacobian(n, n);
  Vector residual(n);
  for (int step = 0; step < tolerance::kShapeRefinementSteps; ++step) {
    // The state after each phase, and the time that remains after it.
    double a[kPhaseCount], v[kPhaseCount], remaining[kPhaseCount];
    double p_end = 0.0, v_end = in.v0, a_end = in.a0, total = 0.0;
    for (int i = 0; i < n; ++i) {
      const double h = t[phases[i]], j = jerk_signs[phases[i]];
      p_end += h * (v_end + h * (a_end / 2 + h * j / 6));
      v_end += h * (a_end + h * j / 2);
      a_end += j * h;
      a[i] = a_end;
      v[i] = v_end;
      total += h;
    }
    double after = 0.0;
    for (int i = n; i-- > 0;) {
      remaining[i] = after;
      after += t[phases[i]];
    }
    jacobian.setZero();
    for (int e = 0; e < levels; ++e) {
      const int last = constrained[e];
      for (int i = 0; i <= last; ++i) jacobian(e, i) = jerk_signs[phases[i]];
      residual(e) = a[last] - target[e];
    }
    for (int i = 0; i < n; ++i) {
      const double j = jerk_signs[phases[i]], r = remaining[i];
      jacobian(levels, i) = 1.0;
      jacobian(levels + 1, i) = a[i] + j * r;
      if (equations == 3) jacobian(levels + 2, i) = v[i] + r * (a[i] + j * r / 2);
    }
    residual(levels) = total - in.tf;
    residual(levels + 1) = v_end - in.vf;
    if (equations == 3) residual(levels + 2) = p_end - in.dp;
    // The rows and columns span many decades (a long hold multiplies the position's
    // entries): equilibrate both, and let every pivot count (the iteration corrects a
    // rough step; a singular one shows as non-finite).
    Vector row_scale(n), column_scale(n);
    for (int r = 0; r < n; ++r) {
      const double m = jacobian.row(r).cwiseAbs().maxCoeff();
      row_scale(r) = m > 0.0 ? 1.0 / m : 1.0;
    }
    jacobian = row_scale.asDiagonal() * jacobian;
    for (int c = 0; c < n; ++c) {
      const double m = jacobian.col(c).cwiseAbs().maxCoeff();
      column_scale(c) = m > 0.0 ? 1.0 / m : 1.0;
    }
    jacobian = jacobian * column_scale.asDiagonal();
    Eigen::FullPivLU<Matrix> lu(jacobian);
    lu.setThreshold(0.0);
    const Vector delta =
        column_scale.cwiseProduct(lu.solve(Vector(row_scale.cwiseProduct(residual))));
    if (!delta.allFinite()) return false;
    double largest = 0.0;
    for (int i = 0; i < n; ++i) {
      t[phases[i]] -= delta(i);
      largest = std::max(largest, std::abs(delta(i)) / std::max(1.0, std::abs(t[phases[i]])));
    }
    if (!(largest > tolerance::kShapeRefinementConverged)) break;
  }
  return true;
}

}  // namespace otgen::detail
