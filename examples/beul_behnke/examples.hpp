// The three examples of Beul & Behnke 2017 (issue 11): each runs its flights, checks them,
// writes CSV files, gnuplot scripts and SVG plots into `output` (staged) and appends what it
// did and checked to `summary`. Returns whether every check passed.
#pragma once

#include <filesystem>
#include <string>

#include "common.hpp"

namespace beul_behnke {

// Fig. 3 / Fig. 4: a target moving at 0.5 m/s, replanned every 0.2 s without and with
// prediction of its motion.
bool run_moving_target(const std::filesystem::path& gnuplot, StagedOutput& output,
                       std::string& summary);
// Fig. 7: the aerobatic flight through three waypoints (calculate_waypoints).
bool run_waypoints(const std::filesystem::path& gnuplot, StagedOutput& output,
                   std::string& summary);
// Fig. 5 / Fig. 6: a 5 m flight with a lateral gust, and with noise on the measured lateral
// velocity, replanned every 0.2 s without axis synchronization.
bool run_disturbance(const std::filesystem::path& gnuplot, StagedOutput& output,
                     std::string& summary);

}  // namespace beul_behnke
