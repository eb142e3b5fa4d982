// The order in which Step 2 tries the position fixed-duration shapes, keyed by the reached
// limits of the axis' own Step-1 optimum: the shapes in the order of how often they gave the
// profile of the synchronization time, then every other shape in index order.
//
// The order is measured, not derived: tests/tools/step2_shape_census.cpp (build target
// otgen_step2_census) solves 2,000,000 random problems of the property test's generator
// (tests/support/sync_property, 2 to 7 axes, the census' own seed 0x5F0C57E92026, not the
// tests'), asks Step 2 of every position axis for the slowest axis' minimum in the shapes'
// index order (6,917,848 solves), and counts the shape that gave each profile per reached-limit
// case of the axis' optimum; it prints this table. Every shape that gave a profile there is
// listed, most frequent first (the twelve most frequent covered 88.8% of ACC1_VEL's solves to
// 97.7% of NONE's; the whole list all of them). The reference sets of tests/data were not used
// to choose it. The control signs of the optimum are left out of the key (a UDUD optimum was 1
// solve in 333 000), and so is the ratio T / t_min (keyed by it as well, the mean tries changed
// by less than 5%).
//
// The order only changes which shape is tried first, never which durations have a profile:
// every shape is still tried (search in fixed_duration.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "generated/position_step2.hpp"
#include "otgen/types.hpp"

namespace otgen::detail {

inline constexpr std::size_t kReachedLimitCases = 8;  // the enumerators of ReachedLimits

using PositionShapeOrder = std::array<std::uint8_t, generated::kPositionStep2CaseCount>;

namespace step2_order {

using C = generated::PositionStep2Case;
using Measured = std::initializer_list<C>;

// Indexed by ReachedLimits (its enumerator values); printed by otgen_step2_census.
// clang-format off
inline constexpr std::array<Measured, kReachedLimitCases> kMeasured{{
    // ACC0_ACC1_VEL
    {C::UdduAcc0Acc1Vel, C::UdduAcc0Plateau1, C::UdduAcc0Vel, C::UdduPlateau0Acc1, C::UdduPlateau0,
     C::UdduVel, C::UdudAcc0Plateau1, C::UdudT3456, C::UdduAcc1Vel, C::UdudAcc0Vel,
     C::UdduT34567Vel, C::UdudT1256, C::UdudAcc0Acc1Vel, C::UdduPlateau1, C::UdudAcc1Vel,
     C::UdudVel, C::UdudT34567AccMid, C::UdudT2567, C::UdduPlateau0Swing, C::UdduT2347,
     C::UdduT3457, C::UdudPlateau1, C::UdduT3456, C::UdudT3457, C::UdduT14567Vel, C::UdudT1257,
     C::UdudT3457Swing, C::UdudT3567, C::UdduVelSwing, C::UdduT23457Vel, C::UdduT2345,
     C::UdduT34567Acc1, C::UdudT34567Acc1, C::UdduVelAlt, C::UdudT12567Acc1, C::UdudT2356,
     C::UdduT234567VelAcc1, C::UdudT23457Vel, C::UdduT12347Vel, C::UdduT23456Vel,
     C::UdduT123456Acc0Vel, C::UdduT1234, C::UdduT13456Vel, C::UdudT3567Swing, C::UdudT1356,
     C::UdudT1257Alt, C::UdudT123456Acc0AccMid, C::UdduT12345Vel, C::UdudT2357, C::UdudT23567Acc1,
     C::UdudT13456AccMid, C::UdudT1357, C::UdudT14567Vel, C::UdudT234567AccMidAcc1},
    // ACC0_ACC1
    {C::UdduAcc0Plateau1, C::UdduAcc0Vel, C::UdduPlateau0Acc1, C::UdduPlateau0, C::UdduAcc0Acc1Vel,
     C::UdduVel, C::UdudAcc0Plateau1, C::UdudT3456, C::UdduPlateau1, C::UdudAcc0Vel, C::UdudT1256,
     C::UdudT123456Acc0AccMid, C::UdudAcc1Vel, C::UdudAcc0Acc1Vel, C::UdduAcc1Vel, C::UdudVel,
     C::UdudT34567AccMid, C::UdduT34567Vel, C::UdudT2567, C::UdduT2347, C::UdudPlateau1,
     C::UdudT3457, C::UdduT3456, C::UdudT2356, C::UdduT3457, C::UdduT14567Vel, C::UdudT1257,
     C::UdduT2345, C::UdduPlateau0Swing, C::UdudT3457Swing, C::UdudT3567, C::UdudT34567Acc1,
     C::UdduT34567Acc1, C::UdduT12347Vel, C::UdduT23457Vel, C::UdudT12567Acc1, C::UdudT2357,
     C::UdudT23457Vel, C::UdduT1234, C::UdudT1356, C::UdudT23456AccMid, C::UdduVelSwing,
     C::UdduT23456Vel, C::UdudT12356Acc0, C::UdudT13456AccMid, C::UdudT23567Acc1,
     C::UdudT234567AccMidAcc1, C::UdduVelAlt, C::UdduT123456Acc0Vel, C::UdudT1357,
     C::UdudT1234567Acc0AccMidAcc1, C::UdudT1257Alt, C::UdudT3567Swing},
    // ACC1_VEL
    {C::UdudT3456, C::UdduPlateau0Acc1, C::UdduT2347, C::UdduPlateau0, C::UdduVel, C::UdduT34567Vel,
     C::UdduAcc1Vel, C::UdudT1256, C::UdudT34567AccMid, C::UdduT3457, C::UdudVel, C::UdduPlateau1,
     C::UdudT3457, C::UdudT2567, C::UdduT2345, C::UdduT3456, C::UdudPlateau1, C::UdudT1257,
     C::UdduT14567Vel, C::UdduAcc0Acc1Vel, C::UdudAcc0Plateau1, C::UdudT3567, C::UdudAcc0Vel,
     C::UdudT3457Swing, C::UdduPlateau0Swing, C::UdudT2356, C::UdduT23457Vel, C::UdduVelSwing,
     C::UdduAcc0Vel, C::UdudT2357, C::UdduVelAlt, C::UdudT3567Swing, C::UdudT34567Acc1,
     C::UdudT23457Vel, C::UdduT1234, C::UdudAcc1Vel, C::UdduT13456Vel, C::UdudT1356,
     C::UdudT14567Vel, C::UdudT1357, C::UdudT23567Acc1, C::UdudT23457AccMid,
     C::UdudT234567AccMidAcc1, C::UdudT1257Alt, C::UdudT12567Acc1, C::UdudAcc0Acc1Vel,
     C::UdduT12347Vel, C::UdduT234567VelAcc1},
    // ACC0_VEL
    {C::UdduAcc0Vel, C::UdudAcc0Plateau1, C::UdduVel, C::UdudAcc0Vel, C::UdudAcc0Acc1Vel,
     C::UdudVel, C::UdduPlateau0, C::UdudPlateau1, C::UdudAcc1Vel, C::UdduAcc0Plateau1,
     C::UdduPlateau1, C::UdudT3456, C::UdudT34567AccMid, C::UdudT3457, C::UdudT2567, C::UdduT3457,
     C::UdudT1256, C::UdudT34567Acc1, C::UdudT3567, C::UdduPlateau0Swing, C::UdudT12567Acc1,
     C::UdduAcc0Acc1Vel, C::UdduT2347, C::UdduT34567Vel, C::UdudT23457Vel, C::UdduVelSwing,
     C::UdudT3457Swing, C::UdduVelAlt, C::UdduT23457Vel, C::UdudT1257, C::UdduT3456,
     C::UdduT12347Vel, C::UdudT2356, C::UdudT14567Vel, C::UdduAcc1Vel, C::UdduT14567Vel,
     C::UdudT2357, C::UdduT1234, C::UdudT3567Swing, C::UdduT13456Vel, C::UdudT1357, C::UdduT2345,
     C::UdduT12345Vel, C::UdudT23567Acc1, C::UdudT1356, C::UdduT234567VelAcc1, C::UdudT1257Alt,
     C::UdduT123456Acc0Vel, C::UdudT12356Acc0, C::UdudT123567Acc0Acc1},
    // VEL
    {C::UdduVel, C::UdduPlateau0, C::UdudVel, C::UdudT3456, C::UdduPlateau1, C::UdudT3457,
     C::UdduT2347, C::UdduT3457, C::UdudT1256, C::UdudPlateau1, C::UdduPlateau0Swing, C::UdudT1257,
     C::UdudT34567AccMid, C::UdudT2567, C::UdudT2356, C::UdudT3567, C::UdduT34567Vel,
     C::UdduAcc0Acc1Vel, C::UdduVelSwing, C::UdduT23457Vel, C::UdduT14567Vel, C::UdudT3457Swing,
     C::UdduVelAlt, C::UdudT23457Vel, C::UdduT3456, C::UdduT2345, C::UdudT2357, C::UdduT12347Vel,
     C::UdudT14567Vel, C::UdduAcc0Vel, C::UdduAcc1Vel, C::UdudT1357, C::UdudT34567Acc1,
     C::UdudT1356, C::UdudT12567Acc1, C::UdudT3567Swing, C::UdudT1257Alt, C::UdduT13456Vel,
     C::UdduT1234, C::UdudAcc1Vel, C::UdudT23567Acc1, C::UdduT12345Vel, C::UdudAcc0Plateau1,
     C::UdudT2357Alt, C::UdduT123456Acc0Vel, C::UdduT234567VelAcc1, C::UdudT23457AccMid,
     C::UdduT23456Vel, C::UdudT13456Vel, C::UdudT234567AccMidAcc1, C::UdduPlateau1Swing,
     C::UdudVelAlt, C::UdudT2357Swing},
    // ACC1
    {C::UdduPlateau0, C::UdduPlateau1, C::UdduPlateau0Acc1, C::UdduAcc0Plateau1, C::UdduVel,
     C::UdudT1256, C::UdudT3456, C::UdudVel, C::UdudPlateau1, C::UdduAcc1Vel, C::UdduT2347,
     C::UdduT14567Vel, C::UdudT2567, C::UdudT1257, C::UdudAcc0Plateau1, C::UdudT3457,
     C::UdudT13456AccMid, C::UdudT2356, C::UdudT34567AccMid, C::UdduT3457, C::UdduT34567Vel,
     C::UdduT3456, C::UdudAcc0Vel, C::UdduPlateau0Swing, C::UdduT2345, C::UdduAcc0Acc1Vel,
     C::UdudT3457Swing, C::UdudT1357, C::UdudT2357, C::UdudT3567, C::UdudT123456Acc0AccMid,
     C::UdduAcc0Vel, C::UdudAcc1Vel, C::UdduT1234, C::UdduT23457Vel, C::UdudT23457Vel, C::UdudT1356,
     C::UdduVelSwing, C::UdudT13457AccMid, C::UdudT12567Acc1, C::UdudT23567Acc1, C::UdudT34567Acc1,
     C::UdudT234567AccMidAcc1, C::UdudT3567Swing, C::UdduT13456Vel, C::UdudAcc0Acc1Vel,
     C::UdduT23456Vel, C::UdduT12347Vel, C::UdudT23457AccMid, C::UdudT14567Vel,
     C::UdudT1234567Acc0AccMidAcc1, C::UdduT12345Vel, C::UdduVelAlt},
    // ACC0
    {C::UdduPlateau0, C::UdduAcc0Vel, C::UdduVel, C::UdduAcc0Plateau1, C::UdduPlateau1,
     C::UdudAcc0Vel, C::UdudAcc1Vel, C::UdudAcc0Acc1Vel, C::UdudVel, C::UdudT2356,
     C::UdudAcc0Plateau1, C::UdduPlateau0Acc1, C::UdudPlateau1, C::UdudT3456, C::UdudT12356Acc0,
     C::UdudT3457, C::UdudT34567AccMid, C::UdudT1256, C::UdudT2567, C::UdduT2347, C::UdduT3457,
     C::UdudT3567, C::UdduT23457Vel, C::UdduT12347Vel, C::UdudT34567Acc1, C::UdudT3457Swing,
     C::UdduPlateau0Swing, C::UdudT2357, C::UdduAcc0Acc1Vel, C::UdudT1257, C::UdduT3456,
     C::UdudT12567Acc1, C::UdudT23457Vel, C::UdduT34567Vel, C::UdduT1234, C::UdudT1356,
     C::UdduVelSwing, C::UdduT14567Vel, C::UdudT123456Acc0AccMid, C::UdduT2345, C::UdduAcc1Vel,
     C::UdudT1357, C::UdudT23567Acc1, C::UdudT14567Vel, C::UdduVelAlt, C::UdduT13456Vel,
     C::UdudT3567Swing},
    // NONE
    {C::UdduPlateau0, C::UdduVel, C::UdduPlateau1, C::UdudPlateau1, C::UdudT1356, C::UdudVel,
     C::UdudT1256, C::UdudT3456, C::UdduT2347, C::UdudT1257, C::UdudT3457, C::UdduAcc0Plateau1,
     C::UdudT2567, C::UdduAcc0Acc1Vel, C::UdduPlateau0Acc1, C::UdudT34567AccMid, C::UdduT14567Vel,
     C::UdduT3457, C::UdduPlateau0Swing, C::UdduT23457Vel, C::UdudAcc1Vel, C::UdduAcc0Vel,
     C::UdudT1357, C::UdudT2357, C::UdduT12347Vel, C::UdudT2356, C::UdudT3567, C::UdduAcc1Vel,
     C::UdudT3457Swing, C::UdduT3456, C::UdduT34567Vel, C::UdduVelSwing, C::UdudT23457Vel,
     C::UdudT12567Acc1, C::UdduT1234, C::UdduT2345, C::UdudAcc0Plateau1, C::UdudT123456Acc0AccMid,
     C::UdduVelAlt, C::UdudT34567Acc1, C::UdudAcc0Vel, C::UdudT12356Acc0, C::UdudT23567Acc1,
     C::UdudT14567Vel, C::UdduT13456Vel, C::UdudT13456AccMid, C::UdudT234567AccMidAcc1,
     C::UdudAcc0Acc1Vel, C::UdudT1257Alt, C::UdduT123456Acc0Vel, C::UdudT13456Vel,
     C::UdudT13457AccMid, C::UdudT3567Swing, C::UdduT34567Acc1, C::UdduT234567VelAcc1,
     C::UdudT23457AccMid, C::UdduT12345Vel, C::UdudT13567Acc1, C::UdudT1234567Acc0AccMidAcc1,
     C::UdudT1356Alt},
}};
// clang-format on

// The measured shapes, then the others in index order: a permutation of every shape (a shape
// listed twice fails the static_assert below).
constexpr PositionShapeOrder full_order(const Measured& measured) noexcept {
  PositionShapeOrder order{};
  std::array<bool, generated::kPositionStep2CaseCount> listed{};
  std::size_t n = 0;
  for (const C c : measured) {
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
  for (std::size_t l = 0; l < kReachedLimitCases; ++l) orders[l] = full_order(kMeasured[l]);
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
