// Step 1's last resort for a start just off a final piece: Step 2 at durations just above the
// piece's own.
#pragma once

#include <cstddef>

#include "otgen/axis.hpp"

namespace otgen::detail {

// For a position problem (fixed target, start inside the limits) that no Step-1 case solved:
// where a final piece's end state (a lone ramp, hold or cruise, a ramp pair, ...) misses the
// target by at most kNearFinalPiece, the remainder lies just off that piece's manifold (a
// synchronized profile replanned near its end from a state the frame change rounded: its
// corrections are 1e-10 of the piece, which the generated polynomials lose to cancellation).
// Then Step 2 is tried at the nearest such piece's duration times 1 + kNearPieceStretchFirst,
// growing by kNearPieceStretchGrowth, at most kNearPieceStretches times; the first profile found
// is written to `out`. It is a valid profile, an upper bound of the optimum, which lies within
// the correction of the piece's duration. Counts the Step-2 shapes tried in `tried`.
bool rescue_near_final_piece(const AxisProblem& problem, Profile& out, std::size_t& tried) noexcept;

}  // namespace otgen::detail
