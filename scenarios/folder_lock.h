#pragma once
// One writer per results folder: an advisory lock (flock) on the folder's
// plume.lock, which holds the writer's pid. The kernel drops the lock when
// the holder exits or is killed, so a stale lock file never blocks anyone;
// the file itself stays (removing it would race with the next writer).

#include <filesystem>
#include <string>

#include "scenarios/batch_error.h"

namespace plume::scenarios {

class FolderLock {
 public:
  // Locks `dir` (creating it) for `command` ("plume run", ...). Throws
  // BatchError naming the holder's pid when another process holds it, and
  // before creating anything in a non-empty folder that is not a results
  // folder.
  FolderLock(const std::filesystem::path& dir, const std::string& command);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int fd_ = -1;
};

// True when `dir` holds nothing but what a results folder may hold before
// its scenario.json (the lock file, the scratch folder, batch.json, a
// temporary file of an interrupted atomic write).
bool is_fresh_results_folder(const std::filesystem::path& dir);

// "DIR is not empty and holds no scenario.json: ... choose another folder for COMMAND".
BatchError not_a_results_folder(const std::filesystem::path& dir, const std::string& command);

}  // namespace plume::scenarios
