#pragma once
// Writes a results folder survives: whole-file replacement through a
// temporary file and a rename (a reader sees the old file or the new one,
// never half of one), and an append-only file that grows by whole blocks
// (a failed or short write is cut back, so the file ends on the last block
// that was written whole).
//
// Test hook: with PLUME_FAULT_APPEND_LIMIT_BYTES=N in the environment, an
// append that would take a file past N bytes writes only up to N and then
// fails with ENOSPC, as a full disk does.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace plume::scenarios {

// A write to a results file failed; the message names the file and why.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `content` to `path` via `path` + ".tmp" in the same folder, fsyncs
// it, renames it over `path` and fsyncs the folder. Throws WriteError (the
// temporary file is removed, `path` is untouched).
void write_text_file_atomically(const std::filesystem::path& path, std::string_view content);

class AppendOnlyFile {
 public:
  // Opens (creating) `path` for appending; its current size is the last
  // whole block. Throws WriteError.
  explicit AppendOnlyFile(const std::filesystem::path& path);
  ~AppendOnlyFile();
  AppendOnlyFile(const AppendOnlyFile&) = delete;
  AppendOnlyFile& operator=(const AppendOnlyFile&) = delete;

  // One write(2) of `block`. On a failed or short write the file is cut
  // back to its size before the call and WriteError is thrown; the file
  // then refuses every later append (nothing may land after a gap).
  void append(std::string_view block);
  // fsync; throws WriteError.
  void sync();
  // sync() if `interval` has passed since the last one.
  void sync_every(std::chrono::steady_clock::duration interval);
  std::uintmax_t size_bytes() const { return size_bytes_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uintmax_t size_bytes_ = 0;
  std::uintmax_t fault_limit_bytes_ = 0;  // 0: no injected fault
  bool broken_ = false;
  std::chrono::steady_clock::time_point last_sync_;
};

}  // namespace plume::scenarios
