#pragma once
// DDS Security for a participant: the properties of Fast DDS 2.9's built-in
// plugins (builtin.PKI-DH authentication, builtin.Access-Permissions,
// builtin.AES-GCM-GMAC) pointing at one identity of a credentials folder
// made by `plume keys` (scenarios/security/key_maker.h for the layout).
//
// Before a participant is created the folder is checked here, so a mistake
// gets a message naming the file and the reason instead of Fast DDS's null
// participant: a missing file, a certificate not signed by the folder's CA,
// one expired or not yet valid, a governance or permissions document whose
// signature does not verify against the CA.

#include <string>

namespace eprosima::fastrtps::rtps {
class PropertyPolicy;
}

namespace plume::components::dds {

struct DdsSecurity {
  std::string dir;       // credentials folder; empty: security off
  std::string identity;  // the role in it: "world", "scorer", a vehicle id
  bool enabled() const { return !dir.empty(); }
};

// Throws std::runtime_error with the file and the reason if the identity
// cannot be used.
void check_credentials(const DdsSecurity& security);

// Adds the plugin properties for `security` (checked first) to `policy`.
void add_security_properties(const DdsSecurity& security, eprosima::fastrtps::rtps::PropertyPolicy& policy);

}  // namespace plume::components::dds
