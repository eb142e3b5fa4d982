// How the CLI names the synchronization a multi-axis trajectory got (otgen batch's
// sync_applied column, otgen plan's "sync" line).
#pragma once

#include <fmt/format.h>

#include <string>

#include "otgen/phase_synchronization.hpp"

namespace otgen::cli {

// "time", "phase", ...; a fallback from phase synchronization with its reason, e.g.
// "time (condition 1: collinearity)".
inline std::string sync_applied_text(Synchronization applied, PhaseFallback fallback) {
  if (fallback == PhaseFallback::None) return synchronization_name(applied);
  return fmt::format("{} ({})", synchronization_name(applied), phase_fallback_name(fallback));
}

}  // namespace otgen::cli
