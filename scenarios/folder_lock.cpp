#include "scenarios/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string_view>

#include "scenarios/batch_error.h"
#include "scenarios/results_files.h"

namespace plume::scenarios {

namespace fs = std::filesystem;

namespace {

std::string holder_of(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string pid(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "another process" : "process " + pid;
}

}  // namespace

BatchError not_a_results_folder(const fs::path& dir, const std::string& command) {
  return BatchError(dir.string() + " is not empty and holds no " + results_files::kScenario +
                    ": it is not a results folder of plume (or has lost its scenario); choose another folder for " +
                    command);
}

FolderLock::FolderLock(const fs::path& dir, const std::string& command) : dir_(dir) {
  // Leave no lock file in a folder that is someone else's.
  if (!fs::exists(dir / results_files::kLock) && !fs::exists(dir / results_files::kScenario) &&
      !is_fresh_results_folder(dir)) {
    throw not_a_results_folder(dir, command);
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw BatchError("cannot create the results folder " + dir.string() + ": " + ec.message());
  const fs::path path = dir / results_files::kLock;
  // CLOEXEC: the processes of a run must not keep the folder locked.
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw BatchError("cannot open the lock file " + path.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string holder = holder_of(fd_);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      throw BatchError(dir.string() + " is being written by " + holder + " (lock " + path.string() +
                       "); wait for it to finish, or choose another folder for " + command);
    }
    throw BatchError("cannot lock " + path.string() + ": " + std::strerror(err));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    // The lock holds without the pid; only the message to a second writer is poorer.
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

bool is_fresh_results_folder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return true;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const std::string suffix = results_files::kTempSuffix;
    const bool temporary = name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
    // batch.json comes first and a kill may stop a batch before its scenario.json.
    if (name != results_files::kLock && name != results_files::kTempDir && name != results_files::kBatch && !temporary) {
      return false;
    }
  }
  return !ec;
}

}  // namespace plume::scenarios
