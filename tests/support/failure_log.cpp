#include "support/failure_log.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

namespace otgen::testing {

void FailureLog::report() const {
  const char* all = std::getenv("OTGEN_TEST_PRINT_ALL");
  const std::size_t printed = all && std::string(all) == "1" ? entries_.size() : kMaxPrinted;
  for (std::size_t i = 0; i < entries_.size() && i < printed; ++i) {
    SCOPED_TRACE(entries_[i].where);
    ADD_FAILURE() << what_ << ": " << entries_[i].message;
  }
  if (entries_.size() > printed) {
    std::printf("[ %s ] %zu more failures not printed\n", what_.c_str(), entries_.size() - printed);
  }
  EXPECT_EQ(entries_.size(), 0u) << what_ << ": failures (first " << printed << " printed above)";
}

std::string format(const char* fmt, double a, double b, double c) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace otgen::testing
