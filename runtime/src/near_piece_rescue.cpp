#include "near_piece_rescue.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "candidate.hpp"
#include "generated/position_step1.hpp"
#include "normalization.hpp"
#include "tolerances.hpp"

namespace otgen::detail {

namespace {

// The shortest duration (seconds) of a final piece whose end state is within kNearFinalPiece
// of the target (normalized, relative to the magnitudes of the state), or infinity.
double nearest_final_piece(const AxisProblem& problem) noexcept {
  const Scale scale = scale_of(problem);
  constexpr int kPinnedPair = static_cast<int>(generated::PositionStep1Case::UdudNone);
  double best = std::numeric_limits<double>::infinity();
  for (const Direction d : {Direction::Up, Direction::Down}) {
    const generated::CaseInput in = normalized_input(problem, scale, d);
    const double near = tolerance::kNearFinalPiece;
    for (int index = 0; index < generated::kPositionStep1CaseCount; ++index) {
      const generated::CaseInfo& info = generated::kPositionStep1Cases[index];
      const bool piece = info.final_piece != generated::FinalPiece::None || index == kPinnedPair;
      if (!piece || info.degree != 0) continue;
      generated::Durations t;
      Candidate c;
      if (!generated::position_step1_durations(index, in, 0.0, t) ||
          (index != kPinnedPair && !final_piece_durations(t))) {
        continue;
      }
      // Integrated in full unless it failed a limit or a duration (position_error NaN then).
      validate_candidate(in, info.jerk_signs, t, c, Interface::Position);
      const State& end = c.boundary[kPhases];
      if (!(std::abs(c.position_error) <= near * std::max(1.0, std::abs(in.dp))) ||
          !(std::abs(end.v - in.vf) <= near * std::max({1.0, std::abs(in.v0), std::abs(in.vf)})) ||
          !(std::abs(end.a - in.af) <= near * std::max({1.0, std::abs(in.a0), std::abs(in.af)}))) {
        continue;
      }
      best = std::min(best, c.duration * scale.time);
    }
  }
  return best;
}

}  // namespace

bool rescue_near_final_piece(const AxisProblem& problem, Profile& out,
                             std::size_t& tried) noexcept {
  const double piece = nearest_final_piece(problem);
  if (!(piece > 0.0 && std::isfinite(piece))) return false;
  double stretch = tolerance::kNearPieceStretchFirst;
  for (int k = 0; k < tolerance::kNearPieceStretches; ++k) {
    const double duration = piece * (1.0 + stretch);
    stretch *= tolerance::kNearPieceStretchGrowth;
    if (!is_error(solve_fixed_duration(problem, duration, out, Direction::Up, -1, &tried))) {
      return true;
    }
  }
  return false;
}

}  // namespace otgen::detail
