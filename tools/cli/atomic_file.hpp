// An output file that appears only when complete: it is written to a temporary file in
// the target's directory and renamed over the target by commit(). If commit() is never
// reached (an error, an exception), the destructor removes the temporary file, so a failed
// run leaves no partial output behind. A command with several outputs stages them all and
// commits them with commit_together(): all of them appear, or none changes.
#pragma once

#include <filesystem>
#include <fstream>
#include <span>
#include <string_view>

namespace otgen::cli {

class AtomicFile {
 public:
  // Creates the temporary file (removed on SIGINT/SIGTERM/SIGHUP, interrupt_cleanup.hpp).
  // Throws CliError naming the target if it cannot be created, if the target is a directory
  // or if its directory is missing or not writable.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return stream_; }
  // Where the data goes until commit(), for readers and writers other than stream()
  // (e.g. gnuplot): call close_stream() first.
  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  // Flushes and closes stream(); throws CliError on a write error.
  void close_stream();

  // Flushes, checks for write errors and renames the file into place. Throws CliError.
  void commit();

 private:
  friend void commit_together(std::span<AtomicFile* const> files);

  // Throws CliError if the target is a directory (a rename over it would fail).
  void check_target() const;

  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream stream_;
  int cleanup_slot_ = -1;  // temp_ in the interrupt cleanup's registry
  bool committed_ = false;
};

// Commits `files` as one: every stream is closed and checked and every target checked
// before the first rename; if a rename still fails, the targets already renamed get their
// earlier content back (or are removed if they did not exist). Throws CliError.
void commit_together(std::span<AtomicFile* const> files);

// Whether two names mean the same file: for existing files std::filesystem::equivalent
// (hard links, symlinks); otherwise the weakly canonical absolute paths ("r.csv", "./r.csv",
// "d/../r.csv").
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

// Throws CliError "TARGET: cannot write: ..." if `target` is a directory or the directory
// that would hold it is missing or not writable: for a check before the work, not after it.
void check_output_directory(const std::filesystem::path& target);

// Throws CliError (usage, exit code 2) if `output` names one of `inputs`, however spelled:
// writing it would destroy the data it is computed from.
void check_not_an_input(const std::filesystem::path& output,
                        std::span<const std::filesystem::path> inputs, std::string_view command);

}  // namespace otgen::cli
