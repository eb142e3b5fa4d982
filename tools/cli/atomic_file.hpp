// An output file that appears only when complete: it is written to a temporary file in
// the target's directory and renamed over the target by commit(). If commit() is never
// reached (an error, an exception), the destructor removes the temporary file, so a failed
// run leaves no partial output behind.
#pragma once

#include <filesystem>
#include <fstream>

namespace otgen::cli {

class AtomicFile {
 public:
  // Creates the temporary file. Throws CliError if it cannot be created.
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
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream stream_;
  bool committed_ = false;
};

}  // namespace otgen::cli
