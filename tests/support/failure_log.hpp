// Collects a test's failures so that a broken solver does not print ten thousand of them:
// report() prints the first few (with the problem as scoped trace; all of them with
// OTGEN_TEST_PRINT_ALL=1) and asserts that there are none.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace otgen::testing {

class FailureLog {
 public:
  static constexpr std::size_t kMaxPrinted = 20;

  explicit FailureLog(std::string what) : what_(std::move(what)) {}
  void add(std::string where, std::string message) {
    entries_.push_back({std::move(where), std::move(message)});
  }
  std::size_t size() const { return entries_.size(); }
  void report() const;

 private:
  struct Entry {
    std::string where;
    std::string message;
  };
  std::string what_;
  std::vector<Entry> entries_;
};

// printf-style formatting of up to three numbers into a std::string.
std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0);

}  // namespace otgen::testing
