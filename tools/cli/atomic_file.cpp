#include "atomic_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "cli_error.hpp"

namespace otgen::cli {

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  // Same directory as the target, so that the final rename cannot cross file systems.
  temp_ = target_;
  temp_ += fmt::format(".tmp.{}", ::getpid());
  stream_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    throw CliError(fmt::format("{}: cannot create: {}", temp_.string(), std::strerror(errno)));
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  stream_.close();
  std::error_code ignored;
  std::filesystem::remove(temp_, ignored);
}

void AtomicFile::close_stream() {
  if (!stream_.is_open()) return;
  stream_.flush();
  const bool ok = static_cast<bool>(stream_);
  stream_.close();
  if (!ok || stream_.fail()) throw CliError(fmt::format("{}: write error", temp_.string()));
}

void AtomicFile::commit() {
  close_stream();
  std::error_code error;
  std::filesystem::rename(temp_, target_, error);
  if (error) {
    throw CliError(fmt::format("{}: cannot rename to '{}': {}", temp_.string(), target_.string(),
                               error.message()));
  }
  committed_ = true;
}

}  // namespace otgen::cli
