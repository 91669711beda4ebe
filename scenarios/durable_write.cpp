#include "scenarios/durable_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "scenarios/results_files.h"

namespace plume::scenarios {

namespace {

namespace fs = std::filesystem;

WriteError write_error(const fs::path& path, const std::string& what, int err) {
  return WriteError("cannot write " + path.string() + ": " + what + ": " + std::strerror(err));
}

// Writes all of `data` at the file offset; returns false with errno set on
// a failure or a short write (the caller decides what a partial write means).
bool write_all(int fd, std::string_view data, std::size_t& written) {
  written = 0;
  while (written < data.size()) {
    const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (n == 0) {
      errno = ENOSPC;
      return false;
    }
    written += static_cast<std::size_t>(n);
  }
  return true;
}

void sync_folder(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the rename is done; only its durability across a power cut is at stake
  ::fsync(fd);
  ::close(fd);
}

std::uintmax_t fault_limit_from_environment() {
  const char* v = std::getenv("PLUME_FAULT_APPEND_LIMIT_BYTES");
  return v && *v ? std::strtoull(v, nullptr, 10) : 0;
}

}  // namespace

void write_text_file_atomically(const fs::path& path, std::string_view content) {
  const fs::path tmp = path.string() + results_files::kTempSuffix;
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw write_error(tmp, "open", errno);
  std::size_t written = 0;
  const bool ok = write_all(fd, content, written);
  const int err = errno;
  const bool synced = ok && ::fsync(fd) == 0;
  const int sync_err = errno;
  const bool closed = ::close(fd) == 0;
  if (!ok || !synced || !closed) {
    ::unlink(tmp.c_str());
    throw write_error(tmp, !ok ? "write" : !synced ? "fsync" : "close", !ok ? err : sync_err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw write_error(path, "rename", e);
  }
  sync_folder(path.parent_path());
}

AppendOnlyFile::AppendOnlyFile(const fs::path& path)
    : path_(path), fault_limit_bytes_(fault_limit_from_environment()), last_sync_(std::chrono::steady_clock::now()) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw write_error(path, "open", errno);
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int e = errno;
    ::close(fd_);
    throw write_error(path, "stat", e);
  }
  size_bytes_ = static_cast<std::uintmax_t>(st.st_size);
}

AppendOnlyFile::~AppendOnlyFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendOnlyFile::append(std::string_view block) {
  if (broken_) throw WriteError("cannot write " + path_.string() + ": an earlier write failed");
  std::string_view part = block;
  bool injected = false;
  if (fault_limit_bytes_ > 0 && size_bytes_ + block.size() > fault_limit_bytes_) {
    part = block.substr(0, fault_limit_bytes_ > size_bytes_ ? fault_limit_bytes_ - size_bytes_ : 0);
    injected = true;
  }
  std::size_t written = 0;
  bool ok = write_all(fd_, part, written);
  if (ok && injected) {
    errno = ENOSPC;
    ok = false;
  }
  if (ok) {
    size_bytes_ += written;
    return;
  }
  const int err = errno;
  broken_ = true;
  // Cut back to the last whole block, so the file stays resumable as it is.
  const bool cut = ::ftruncate(fd_, static_cast<off_t>(size_bytes_)) == 0;
  std::string what = "write of " + std::to_string(block.size()) + " bytes (" + std::to_string(written) +
                     " written" + (cut ? ", cut back to " + std::to_string(size_bytes_) + " bytes)" : ", NOT cut back)");
  throw write_error(path_, what, err);
}

void AppendOnlyFile::sync() {
  if (::fsync(fd_) != 0) throw write_error(path_, "fsync", errno);
  last_sync_ = std::chrono::steady_clock::now();
}

void AppendOnlyFile::sync_every(std::chrono::steady_clock::duration interval) {
  if (std::chrono::steady_clock::now() - last_sync_ >= interval) sync();
}

}  // namespace plume::scenarios
