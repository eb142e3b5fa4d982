#include "batch_output.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <string>

#include "number_format.hpp"
#include "sync_text.hpp"

namespace otgen::cli {

void write_results(std::ostream& os, const std::vector<Problem>& problems,
                   const std::vector<ProblemResult>& results) {
  const bool multi_axis = std::any_of(problems.begin(), problems.end(),
                                      [](const Problem& p) { return p.axes.size() > 1; });
  fmt::print(os, "id,status,duration,calc_us{}\n",
             multi_axis ? ",per_dof_min_durations,sync_applied" : "");
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const ProblemResult& r = results[i];
    const bool ok = !is_error(r.status);
    // "nan" for no duration, as in the reference files.
    fmt::print(os, "{},{},{},{:.3f}", problems[i].id, result_name(r.status),
               ok ? format_double(r.duration) : std::string("nan"), r.calc_us);
    if (multi_axis) {
      fmt::print(os, ",{},{}", ok ? join_doubles(r.axis_durations, ";") : "",
                 ok ? sync_applied_text(r.sync_applied, r.phase_fallback) : "");
    }
    os << '\n';
  }
}

void write_segments(std::ostream& os, const std::vector<Problem>& problems,
                    const std::vector<ProblemResult>& results) {
  os << "id,dof,seg,t,j\n";
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (is_error(results[i].status)) continue;
    for (std::size_t k = 0; k < results[i].profiles.size(); ++k) {
      const Profile& profile = results[i].profiles[k];
      std::size_t seg = 0;
      const auto write = [&](double t, double j) {
        if (!(t > 0.0)) return;  // zero-length phases (and an unused brake) are not segments
        fmt::print(os, "{},{},{},{},{}\n", problems[i].id, k, ++seg, format_double(t),
                   format_double(j));
      };
      for (std::size_t b = 0; b < kBrakePhases; ++b) write(profile.brake_t[b], profile.brake_j[b]);
      for (std::size_t phase = 0; phase < kPhases; ++phase)
        write(profile.t[phase], profile.j[phase]);
    }
  }
}

}  // namespace otgen::cli
