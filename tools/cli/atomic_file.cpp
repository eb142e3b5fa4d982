#include "atomic_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <system_error>
#include <vector>

#include "cli_error.hpp"
#include "interrupt_cleanup.hpp"

namespace otgen::cli {

namespace fs = std::filesystem;

namespace {

// A second name for `target`'s current content, so that a failed commit_together() can put
// it back. A hard link costs nothing; a copy serves file systems without links. Nothing
// when the target does not exist yet. Throws CliError before anything was renamed.
std::optional<fs::path> keep_earlier(const fs::path& target) {
  std::error_code error;
  if (!fs::exists(fs::symlink_status(target, error))) return std::nullopt;
  fs::path backup = target;
  backup += fmt::format(".bak.{}", ::getpid());
  fs::remove(backup, error);
  if (::link(target.c_str(), backup.c_str()) == 0) return backup;
  if (fs::copy_file(target, backup, fs::copy_options::overwrite_existing, error)) return backup;
  throw CliError(fmt::format("{}: cannot keep the earlier file while writing: {}", target.string(),
                             error.message()));
}

}  // namespace

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  check_target();
  check_output_directory(target_);
  // Same directory as the target, so that the final rename cannot cross file systems.
  temp_ = target_;
  temp_ += fmt::format(".tmp.{}", ::getpid());
  // Registered before it exists: a signal from here on removes it.
  cleanup_slot_ = register_temp_file(temp_);
  stream_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    const int error = errno;
    unregister_temp_file(cleanup_slot_);
    // The user's name: the temporary file is an implementation detail.
    throw CliError(fmt::format("{}: cannot write: {}", target_.string(), std::strerror(error)));
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  stream_.close();
  std::error_code ignored;
  fs::remove(temp_, ignored);
  unregister_temp_file(cleanup_slot_);
}

void AtomicFile::check_target() const {
  std::error_code ignored;
  if (fs::is_directory(target_, ignored)) {
    throw CliError(fmt::format("{}: cannot write: is a directory", target_.string()));
  }
}

void AtomicFile::close_stream() {
  if (!stream_.is_open()) return;
  stream_.flush();
  const bool ok = static_cast<bool>(stream_);
  stream_.close();
  if (!ok || stream_.fail()) throw CliError(fmt::format("{}: write error", target_.string()));
}

void AtomicFile::commit() {
  close_stream();
  const SignalsDeferred deferred;  // renamed and unregistered as one step
  std::error_code error;
  fs::rename(temp_, target_, error);
  if (error) {
    throw CliError(fmt::format("{}: cannot write (moving the finished file into place failed: {})",
                               target_.string(), error.message()));
  }
  committed_ = true;
  unregister_temp_file(cleanup_slot_);
}

void commit_together(std::span<AtomicFile* const> files) {
  for (AtomicFile* file : files) file->close_stream();
  // A signal during the renames would leave some targets new and some old.
  const SignalsDeferred deferred;
  for (const AtomicFile* file : files) file->check_target();
  // The last rename needs no copy: when it fails, its target has not changed.
  std::vector<std::optional<fs::path>> earlier(files.size());
  std::error_code ignored;
  const auto drop_copies = [&] {
    for (const std::optional<fs::path>& copy : earlier) {
      if (copy) fs::remove(*copy, ignored);
    }
  };
  std::size_t renamed = 0;
  try {
    for (std::size_t i = 0; i + 1 < files.size(); ++i) earlier[i] = keep_earlier(files[i]->target_);
    for (; renamed < files.size(); ++renamed) files[renamed]->commit();
  } catch (const CliError&) {
    for (std::size_t i = 0; i < renamed; ++i) {
      if (earlier[i]) {
        fs::rename(*earlier[i], files[i]->target_, ignored);
        earlier[i].reset();
      } else {
        fs::remove(files[i]->target_, ignored);
      }
    }
    drop_copies();
    throw;
  }
  drop_copies();
}

bool same_file(const fs::path& a, const fs::path& b) {
  // Two existing names: the file system knows (hard links and symlinks included).
  std::error_code error;
  if (fs::exists(a, error) && fs::exists(b, error)) {
    const bool same = fs::equivalent(a, b, error);
    if (!error) return same;
  }
  // Absolute first: weakly_canonical leaves a relative path that does not exist as it is.
  const auto canonical = [](const fs::path& p) {
    std::error_code error;
    const fs::path absolute = fs::absolute(p, error);
    if (error) return p.lexically_normal();
    const fs::path result = fs::weakly_canonical(absolute, error);
    return error ? absolute.lexically_normal() : result;
  };
  return canonical(a) == canonical(b);
}

void check_output_directory(const fs::path& target) {
  std::error_code ignored;
  if (fs::is_directory(target, ignored)) {
    throw CliError(fmt::format("{}: cannot write: is a directory", target.string()));
  }
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code error;
  const fs::file_status status = fs::status(parent, error);
  if (!fs::exists(status)) {
    throw CliError(fmt::format("{}: cannot write: directory '{}' does not exist", target.string(),
                               parent.string()));
  }
  if (!fs::is_directory(status)) {
    throw CliError(
        fmt::format("{}: cannot write: '{}' is not a directory", target.string(), parent.string()));
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0) {
    throw CliError(fmt::format("{}: cannot write: directory '{}': {}", target.string(),
                               parent.string(), std::strerror(errno)));
  }
}

void check_not_an_input(const fs::path& output, std::span<const fs::path> inputs,
                        std::string_view command) {
  for (const fs::path& input : inputs) {
    if (same_file(output, input)) {
      throw CliError(fmt::format("otgen {}: output '{}' is the input '{}': refusing to overwrite "
                                 "it (name another output file)",
                                 command, output.string(), input.string()),
                     kExitUsage);
    }
  }
}

}  // namespace otgen::cli
