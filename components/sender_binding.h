#pragma once
// Binds each name a sample speaks for (a vehicle id, "world") to the sender
// that claimed it first, and refuses that name's samples from any other
// sender. Without DDS Security nothing on the wire proves who a participant
// is, so the first claim wins: the world binds a vehicle id at its announce,
// the scorer at the announce and at the world's RunInfo, a vehicle at the
// RunInfo it accepts. Refusals are counted and said once per offending
// sender on stderr, with the run named.

#include <cstdint>
#include <map>
#include <set>
#include <string>

#include "components/sample_origin.h"

namespace plume::components {

class SenderBinding {
 public:
  // `who`: the component and its run, the start of every message ("plume world (run smoke/3)").
  explicit SenderBinding(std::string who) : who_(std::move(who)) {}

  // Binds `name` to `origin` unless it is bound already. True if `origin`
  // is (now) its sender; otherwise refused as admits() does.
  bool bind(const std::string& name, const SampleOrigin& origin, const char* what);
  // True if `origin` is the sender bound to `name`; otherwise the sample is
  // refused: counted, and the first refusal of each sender said.
  bool admits(const std::string& name, const SampleOrigin& origin, const char* what);
  bool bound(const std::string& name) const { return owners_.count(name) > 0; }
  // The sender bound to `name`, or null.
  const SampleOrigin* owner(const std::string& name) const {
    const auto it = owners_.find(name);
    return it == owners_.end() ? nullptr : &it->second;
  }
  std::size_t bound_count() const { return owners_.size(); }

  // Says `message` once per (sender, message kind): for refusals other than
  // impersonation (an unknown id, an invalid sample from a stranger).
  void say_once(const SampleOrigin& origin, const std::string& kind, const std::string& message);

  std::uint64_t refused() const { return refused_; }
  const std::string& who() const { return who_; }

 private:
  void refuse(const std::string& name, const SampleOrigin& origin, const char* what);

  std::string who_;
  std::map<std::string, SampleOrigin> owners_;
  std::set<std::pair<SampleOrigin, std::string>> said_;
  std::uint64_t refused_ = 0;
};

}  // namespace plume::components
