#pragma once
// Who sent a sample: on Fast DDS the GUID prefix of the sending participant
// (SampleInfo.sample_identity.writer_guid()), on the in-process bus the
// stable id of the component's view of the bus (InProcessBus::participant).
// A handler that binds an id to its sender (world, scorer, vehicles) compares
// these; nothing else about a sender is known without DDS Security.

#include <array>
#include <cstdint>
#include <string>

namespace plume::components {

struct SampleOrigin {
  std::array<std::uint8_t, 12> prefix{};

  bool operator==(const SampleOrigin& o) const { return prefix == o.prefix; }
  bool operator!=(const SampleOrigin& o) const { return prefix != o.prefix; }
  bool operator<(const SampleOrigin& o) const { return prefix < o.prefix; }
  // "01.0f.78.fd.6d.57.1e.e6.00.00.00.00", as Fast DDS prints a GUID prefix.
  std::string text() const;
};

}  // namespace plume::components
