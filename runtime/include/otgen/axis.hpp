// Single-axis time-optimal solve (Step 1): every valid profile and the fastest one.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "otgen/types.hpp"

namespace otgen {

// The Step-1 search: the eight UDDU reached-limit cases in both directions. (The UDUD
// templates are derived and generated too; in Step 1 their solutions are degenerate UDDU
// profiles, so the search leaves them out. Fixed-duration profiles need them.)
constexpr std::size_t kStep1Cases = 8;
constexpr std::size_t kCaseSlots = 2 * kStep1Cases;

// Order in which the (case, direction) slots are tried. The winning slot moves to the
// front (previous-cycle order, docs/method.md section 6); the order never changes the result,
// only the work.
struct CaseOrder {
  std::array<std::uint8_t, kCaseSlots> order{};
  // The fixed-duration (Step 2) slot that last gave the axis its synchronized profile (see
  // solve_fixed_duration's preferred_slot); -1 before the first.
  int fixed_duration_slot = -1;
  CaseOrder() noexcept { reset(); }
  void reset() noexcept {
    for (std::size_t i = 0; i < kCaseSlots; ++i) order[i] = static_cast<std::uint8_t>(i);
    fixed_duration_slot = -1;
  }
  void move_to_front(std::uint8_t slot) noexcept;
};

struct AxisProblem {
  State start;
  State target;  // with Interface::Velocity, target.p is ignored
  Limits limits;
  Interface interface = Interface::Position;
  // Target components left open (default: none, the full target state). Step 1 (solve_axis)
  // gives the time-optimal profile that meets the others; see fix_free_components in
  // synchronization.hpp for the fixed-duration cases (solve_fixed_duration takes none).
  FreeComponents free{};
};

struct AxisSolution {
  Profile optimal;                                 // the time-optimal profile
  std::array<Profile, kMaxValidProfiles> valid{};  // every valid profile, by duration
  std::size_t valid_count = 0;
  std::size_t cases_evaluated = 0;  // work done (for benchmarks): Step-1 cases tried
  // Step-2 (fixed-duration) shapes tried for this axis by the last time synchronization
  // (synchronize_time_solved) that used this solution; 0 after solve_axis (for benchmarks).
  std::size_t shapes_evaluated = 0;
};

// Validates the input (finite values, limit signs, reachable target). Used by the solve,
// the CLI and the API alike. Writes a static message describing the failure.
Result validate_axis_problem(const AxisProblem& problem, const char** message) noexcept;

// Which Step-1 cases a solve evaluates. `SkipImpossible` (the default): a polynomial case a
// necessary condition of its valid profiles rules out, in a few operations, is not evaluated
// (no polynomial, roots or back-substitution; docs/performance.md, section 5);
// the conditions only hold where the validation would reject every candidate of the case, so
// the valid profiles are the same. `All`: every case, as before (tests compare the two).
enum class Step1Cases : std::uint8_t { SkipImpossible, All };

// Solves one axis. With `order` == nullptr the cold order (all cases in index order) is
// used; otherwise the order is used and updated.
Result solve_axis(const AxisProblem& problem, AxisSolution& solution, CaseOrder* order = nullptr,
                  Step1Cases cases = Step1Cases::SkipImpossible) noexcept;

// Step 2: a profile of exactly `duration` (at least the axis' minimum, outside its
// inoperative intervals), through the fixed-duration cases; ErrorSynchronization when none
// of them has one. `first` is the direction tried first (the answer does not depend on it
// when only one direction has a profile of that duration; otherwise the first found is
// taken). `preferred_slot` (a previous result's Profile::slot, which for fixed-duration
// profiles numbers the Step-2 cases) is tried before all others: in a control loop the
// continuation of the last cycle's profile is then found again, not another shape of the
// same duration. `shapes_tried`, when given, is incremented once per (case, direction, pass)
// tried (the work done, for benchmarks). `own_optimum`, the axis' Step-1 optimum when given,
// orders the position cases: the shapes that usually give its slower profiles first (which
// of several valid profiles of the duration is found may depend on it, never whether one
// is). At most 6 * 84 tries per search (position; 6 * 42 velocity), three searches where the
// start is outside the limits (before and after the brake, and after settling the
// acceleration): docs/performance.md. Where no shape has one from a start inside the limits, a
// Step-1 final piece (the remainder of a profile replanned inside its last phases) whose
// duration is `duration` to the synchronization's rounding (1e-10 of max(1 s, duration)) is
// taken, with its own duration; for a target at rest also a shorter one, which then holds the
// target until `duration`. Then, with `own_optimum`: for a target at rest that optimum, then a
// hold of the target; for a start at rest a hold of the start, then that optimum. Last, for a
// target that accelerates, the search to the start of its last ramp, and that ramp.
Result solve_fixed_duration(const AxisProblem& problem, double duration, Profile& out,
                            Direction first = Direction::Up, int preferred_slot = -1,
                            std::size_t* shapes_tried = nullptr,
                            const Profile* own_optimum = nullptr) noexcept;

}  // namespace otgen
