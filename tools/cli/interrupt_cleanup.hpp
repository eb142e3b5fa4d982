// Removal of staged temporary files when the process is interrupted (SIGINT, SIGTERM,
// SIGHUP): a registry of paths that an async-signal-safe handler unlinks before it lets
// the signal end the process as it would have without the handler (so the exit status
// still says "killed by SIGINT"). Exceptions and destructors cannot do this: a signal
// ends the process without unwinding.
#pragma once

#include <signal.h>

#include <filesystem>

namespace otgen::cli {

// Registers `path` for removal on a signal and returns its slot (installing the handler on
// first use). Throws CliError when every slot is taken (more temporary files than any
// command stages).
int register_temp_file(const std::filesystem::path& path);
// Forgets the slot (the file was renamed into place or removed).
void unregister_temp_file(int slot) noexcept;

// Holds SIGINT, SIGTERM and SIGHUP back while it lives: renaming several staged files into
// place is not interrupted halfway; a signal that arrives meanwhile is delivered afterwards.
class SignalsDeferred {
 public:
  SignalsDeferred() noexcept;
  ~SignalsDeferred();
  SignalsDeferred(const SignalsDeferred&) = delete;
  SignalsDeferred& operator=(const SignalsDeferred&) = delete;

 private:
  bool blocked_ = false;
  sigset_t saved_{};  // the mask to restore
};

}  // namespace otgen::cli
