// An output file that appears only when complete: it is written to a temporary file in
// the target's directory and renamed over the target by commit(). If commit() is never
// reached (an error, an exception), the destructor removes the temporary file, so a failed
// run leaves no partial output behind. A command with several outputs stages them all and
// commits them with commit_together(): all of them appear, or none changes.
#pragma once

#include <filesystem>
#include <fstream>
#include <span>

namespace otgen::cli {

class AtomicFile {
 public:
  // Creates the temporary file. Throws CliError if it cannot be created or if the target
  // is a directory.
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

  // Whether two output names mean the same file ("r.csv", "./r.csv", "d/../r.csv"): two
  // AtomicFiles of one target would share a temporary file.
  bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);
  // Throws CliError if the target is a directory (a rename over it would fail).
  void check_target() const;

  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream stream_;
  bool committed_ = false;
};

// Commits `files` as one: every stream is closed and checked and every target checked
// before the first rename; if a rename still fails, the targets already renamed get their
// earlier content back (or are removed if they did not exist). Throws CliError.
void commit_together(std::span<AtomicFile* const> files);

// Whether two output names mean the same file ("r.csv", "./r.csv", "d/../r.csv"): two
// AtomicFiles of one target would share a temporary file.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace otgen::cli
