#include "otgen/trajectory_queries.hpp"

#include <algorithm>
#include <array>

#include "otgen/roots.hpp"

namespace otgen {

namespace {

// One constant-jerk piece of the motion: from `start` (at time `begin`) for `length`.
struct Piece {
  double begin = 0.0;
  double length = 0.0;
  double jerk = 0.0;
  State start{};
  double position_at(double tau) const noexcept {
    return start.p + tau * (start.v + tau * (start.a / 2 + tau * jerk / 6));
  }
};

// The brake's two phases, the seven phases and the continuation after the duration, clipped
// to [0, horizon]; the phases start from the profile's boundary states, as at_time does.
constexpr std::size_t kPieces = kBrakePhases + kPhases + 1;

std::size_t pieces_of(const Profile& p, double horizon, std::array<Piece, kPieces>& out) noexcept {
  std::size_t n = 0;
  double begin = 0.0;
  const auto add = [&](const State& start, double length, double jerk) {
    const double clipped = std::min(length, horizon - begin);
    if (clipped > 0.0) out[n++] = {begin, clipped, jerk, start};
    begin += length;
  };
  add(p.start, p.brake_t[0], p.brake_j[0]);
  add(p.brake_second_start(), p.brake_t[1], p.brake_j[1]);
  for (std::size_t k = 0; k < kPhases; ++k) add(p.boundary[k], p.t[k], p.j[k]);
  if (horizon > begin) add(p.boundary[kPhases], horizon - begin, 0.0);
  return n;
}

double horizon_of(const Profile& p, double horizon) noexcept {
  return horizon < 0.0 ? p.duration : horizon;
}

}  // namespace

PositionExtrema position_extrema(const Profile& profile, double horizon) noexcept {
  const double end = horizon_of(profile, horizon);
  PositionExtrema e{profile.start.p, profile.start.p, 0.0, 0.0};
  const auto consider = [&](double position, double time) {
    if (position < e.min) e = {position, e.max, time, e.time_max};
    if (position > e.max) e = {e.min, position, e.time_min, time};
  };
  std::array<Piece, kPieces> pieces;
  const std::size_t n = pieces_of(profile, end, pieces);
  for (std::size_t i = 0; i < n; ++i) {
    const Piece& piece = pieces[i];
    // Inside the piece: where v(tau) = v + a tau + j tau^2 / 2 is zero.
    const double velocity[] = {piece.start.v, piece.start.a, piece.jerk / 2};
    double roots[kMaxPolynomialDegree];
    const int count = real_roots_in_interval(velocity, 2, 0.0, piece.length, roots);
    for (int r = 0; r < count; ++r) {
      consider(piece.position_at(roots[r]), piece.begin + roots[r]);
    }
    consider(piece.position_at(piece.length), piece.begin + piece.length);
  }
  return e;
}

std::optional<double> first_time_at_position(const Profile& profile, double position, double after,
                                             double horizon) noexcept {
  const double end = horizon_of(profile, horizon);
  if (after <= 0.0 && profile.start.p == position) return 0.0;
  std::array<Piece, kPieces> pieces;
  const std::size_t n = pieces_of(profile, end, pieces);
  for (std::size_t i = 0; i < n; ++i) {
    const Piece& piece = pieces[i];
    const double lo = std::max(0.0, after - piece.begin);
    if (lo > piece.length) continue;
    // p(tau) - position, a cubic in the piece's own time.
    const double cubic[] = {piece.start.p - position, piece.start.v, piece.start.a / 2,
                            piece.jerk / 6};
    double roots[kMaxPolynomialDegree];
    if (real_roots_in_interval(cubic, 3, lo, piece.length, roots) > 0) {
      return piece.begin + roots[0];
    }
  }
  return std::nullopt;
}

}  // namespace otgen
