// The order in which Step 2 tries the position fixed-duration shapes, keyed by the reached
// limits of the axis' own Step-1 optimum: the shapes that most often give the profile of the
// synchronization time first, then every other shape in index order.
//
// The likely shapes are measured, not derived: the winning shape of each Step-2 solve of the
// random synchronization problems (tests/support/sync_property, 1 to 7 axes, base seed of
// the short test run), counted per reached-limit case of the axis' optimum; the 12 most
// frequent of each case, in frequency order. They covered 90% (ACC1_VEL) to 98% (NONE) of
// that case's solves. The reference sets of tests/data were not used to choose them. The
// control signs of the optimum are left out of the key: a UDUD optimum was 1 solve in 333 000,
// and the ratio T / t_min too: keyed by it as well, the mean tries changed by less than 5%.
//
// The order only changes which shape is tried first, never which durations have a profile:
// every shape is still tried (search in fixed_duration.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "generated/position_step2.hpp"
#include "otgen/types.hpp"

namespace otgen::detail {

inline constexpr std::size_t kLikelyShapes = 12;
inline constexpr std::size_t kReachedLimitCases = 8;  // the enumerators of ReachedLimits

using PositionShapeOrder = std::array<std::uint8_t, generated::kPositionStep2CaseCount>;

namespace step2_order {

using C = generated::PositionStep2Case;
using Likely = std::array<C, kLikelyShapes>;

// Indexed by ReachedLimits (its enumerator values).
inline constexpr std::array<Likely, kReachedLimitCases> kLikely{{
    // ACC0_ACC1_VEL
    {{C::UdduAcc0Acc1Vel, C::UdduAcc0Plateau1, C::UdduAcc0Vel, C::UdduPlateau0Acc1, C::UdduVel,
      C::UdduPlateau0, C::UdudAcc0Plateau1, C::UdudT3456, C::UdduAcc1Vel, C::UdudAcc0Vel,
      C::UdduT34567Vel, C::UdudT1256}},
    // ACC0_ACC1
    {{C::UdduAcc0Plateau1, C::UdduAcc0Vel, C::UdduPlateau0Acc1, C::UdduPlateau0, C::UdduAcc0Acc1Vel,
      C::UdduVel, C::UdudAcc0Plateau1, C::UdudT3456, C::UdduPlateau1, C::UdudT123456Acc0AccMid,
      C::UdudT1256, C::UdudAcc0Vel}},
    // ACC1_VEL
    {{C::UdudT3456, C::UdduPlateau0Acc1, C::UdduT2347, C::UdduT34567Vel, C::UdduVel,
      C::UdduPlateau0, C::UdduAcc1Vel, C::UdudT1256, C::UdduT3457, C::UdudT34567AccMid, C::UdudVel,
      C::UdduPlateau1}},
    // ACC0_VEL
    {{C::UdduAcc0Vel, C::UdudAcc0Plateau1, C::UdduVel, C::UdudAcc0Vel, C::UdudAcc0Acc1Vel,
      C::UdudVel, C::UdudPlateau1, C::UdduPlateau0, C::UdudAcc1Vel, C::UdduAcc0Plateau1,
      C::UdduPlateau1, C::UdudT3456}},
    // VEL
    {{C::UdduVel, C::UdduPlateau0, C::UdudVel, C::UdduPlateau1, C::UdudT3456, C::UdduT2347,
      C::UdudT1256, C::UdduT3457, C::UdudT3457, C::UdudPlateau1, C::UdduPlateau0Swing,
      C::UdudT34567AccMid}},
    // ACC1
    {{C::UdduPlateau1, C::UdduPlateau0, C::UdduPlateau0Acc1, C::UdduAcc0Plateau1, C::UdduVel,
      C::UdudT1256, C::UdudT3456, C::UdudVel, C::UdudPlateau1, C::UdduAcc1Vel, C::UdduT2347,
      C::UdduT14567Vel}},
    // ACC0
    {{C::UdduPlateau0, C::UdduAcc0Vel, C::UdduVel, C::UdduAcc0Plateau1, C::UdduPlateau1,
      C::UdudAcc1Vel, C::UdudAcc0Vel, C::UdudAcc0Acc1Vel, C::UdudVel, C::UdudT2356,
      C::UdudAcc0Plateau1, C::UdduPlateau0Acc1}},
    // NONE
    {{C::UdduPlateau0, C::UdduVel, C::UdduPlateau1, C::UdudPlateau1, C::UdudT1356, C::UdudVel,
      C::UdudT1256, C::UdudT3456, C::UdduT2347, C::UdudT1257, C::UdduAcc0Plateau1, C::UdudT2567}},
}};

// The likely shapes, then the others in index order: a permutation of every shape (a likely
// shape listed twice fails the static_assert below).
constexpr PositionShapeOrder full_order(const Likely& likely) noexcept {
  PositionShapeOrder order{};
  std::array<bool, generated::kPositionStep2CaseCount> listed{};
  std::size_t n = 0;
  for (const C c : likely) {
    const auto i = static_cast<std::uint8_t>(c);
    if (listed[i]) return {};
    listed[i] = true;
    order[n++] = i;
  }
  for (std::size_t i = 0; i < listed.size(); ++i) {
    if (!listed[i]) order[n++] = static_cast<std::uint8_t>(i);
  }
  return order;
}

constexpr std::array<PositionShapeOrder, kReachedLimitCases> all_orders() noexcept {
  std::array<PositionShapeOrder, kReachedLimitCases> orders{};
  for (std::size_t l = 0; l < kReachedLimitCases; ++l) orders[l] = full_order(kLikely[l]);
  return orders;
}

constexpr bool is_permutation(const PositionShapeOrder& order) noexcept {
  std::array<bool, generated::kPositionStep2CaseCount> seen{};
  for (const std::uint8_t i : order) {
    if (i >= seen.size() || seen[i]) return false;
    seen[i] = true;
  }
  return true;
}

}  // namespace step2_order

inline constexpr std::array<PositionShapeOrder, kReachedLimitCases> kPositionShapeOrders =
    step2_order::all_orders();

static_assert(static_cast<std::size_t>(ReachedLimits::NONE) + 1 == kReachedLimitCases);
static_assert([] {
  for (const PositionShapeOrder& o : kPositionShapeOrders) {
    if (!step2_order::is_permutation(o)) return false;
  }
  return true;
}());

// The cold order: every shape in index order (no Step-1 optimum to key by).
inline constexpr PositionShapeOrder kPositionIndexOrder = [] {
  PositionShapeOrder order{};
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint8_t>(i);
  return order;
}();

}  // namespace otgen::detail
