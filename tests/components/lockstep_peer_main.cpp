// lockstep_peer: an Echo component alone in its own process on the Fast DDS
// bus, for the cross-process tests and benchmarks.
//   lockstep_peer DOMAIN_ID PARTICIPANT_ID [udp|shm [SECURITY_DIR]]
// With SECURITY_DIR it uses the identity PARTICIPANT_ID there (DDS Security).
// Announces itself as kind "pid:<its pid>", answers every round, exits 0 when
// the master reports the end (RunStatus), 3 after 120 s without an end.
// Delivers on the transport thread unless PLUME_DDS_DELIVERY=waitset.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "components/dds/dds_bus.h"
#include "tests/components/ticker_echo.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DOMAIN_ID PARTICIPANT_ID [udp|shm [SECURITY_DIR]]\n", argv[0]);
    return 2;
  }
  namespace pc = plume::components;
  pc::DdsBusOptions options;
  options.domain_id = static_cast<std::uint32_t>(std::strtoul(argv[1], nullptr, 10));
  if (argc > 3 && std::string(argv[3]) == "udp") options.transport = pc::DdsTransport::kUdp;
  if (argc > 4) options.security = {argv[4], argv[2]};
  options.delivery = pc::dds_delivery_from_environment(pc::DdsDelivery::kTransportThread);
  pc::DdsBus bus(options);
  pc::testing::Echo echo(bus, argv[2], "pid:" + std::to_string(getpid()));
  const auto deadline = pc::Component::Clock::now() + std::chrono::seconds(120);
  const bool ok = pc::spin_until_finished(bus, {&echo}, {&echo}, deadline);
  return ok ? 0 : 3;
}
