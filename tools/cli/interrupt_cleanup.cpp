#include "interrupt_cleanup.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>
#include <mutex>

#include "cli_error.hpp"

namespace otgen::cli {

namespace {

// Fixed storage: the handler may not allocate, lock or touch std::string. A command stages
// a handful of files (outputs, a plot's script and samples, backups).
constexpr std::size_t kSlots = 16;
constexpr std::size_t kPathBytes = 4096;

struct Slot {
  std::atomic<bool> used{false};  // set after `path` is complete, cleared before it changes
  char path[kPathBytes] = {};
};

std::array<Slot, kSlots> slots;
std::mutex registry_mutex;  // registration only (threads); never taken by the handler
constexpr std::array<int, 3> kSignals = {SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_temp_files_and_reraise(int signal_number) {
  for (Slot& slot : slots) {
    if (slot.used.load()) ::unlink(slot.path);  // unlink is async-signal-safe
  }
  // Die of the same signal with the default action, so the parent sees what happened.
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  sigaction(signal_number, &action, nullptr);
  raise(signal_number);
}

void install_handler_once() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = remove_temp_files_and_reraise;
    sigemptyset(&action.sa_mask);
    for (const int s : kSignals) sigaddset(&action.sa_mask, s);  // one cleanup at a time
    for (const int s : kSignals) {
      struct sigaction previous {};
      sigaction(s, nullptr, &previous);
      // A signal the caller ignores (nohup, a shell's background job) stays ignored.
      if (previous.sa_handler != SIG_IGN) sigaction(s, &action, nullptr);
    }
    return true;
  }();
  (void)installed;
}

}  // namespace

int register_temp_file(const std::filesystem::path& path) {
  install_handler_once();
  const std::string& text = path.native();
  if (text.size() >= kPathBytes) {
    throw CliError(fmt::format("{}: path too long for a staged file", text));
  }
  const std::lock_guard<std::mutex> lock(registry_mutex);
  for (std::size_t i = 0; i < kSlots; ++i) {
    Slot& slot = slots[i];
    if (slot.used.load()) continue;
    std::memcpy(slot.path, text.c_str(), text.size() + 1);
    slot.used.store(true);
    return static_cast<int>(i);
  }
  throw CliError(fmt::format("{}: too many files staged at once", text));
}

void unregister_temp_file(int slot) noexcept {
  if (slot < 0 || static_cast<std::size_t>(slot) >= kSlots) return;
  slots[static_cast<std::size_t>(slot)].used.store(false);
}

SignalsDeferred::SignalsDeferred() noexcept {
  sigset_t block;
  sigemptyset(&block);
  for (const int s : kSignals) sigaddset(&block, s);
  blocked_ = pthread_sigmask(SIG_BLOCK, &block, &saved_) == 0;
}

SignalsDeferred::~SignalsDeferred() {
  if (blocked_) pthread_sigmask(SIG_SETMASK, &saved_, nullptr);
}

}  // namespace otgen::cli
