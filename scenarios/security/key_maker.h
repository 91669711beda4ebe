#pragma once
// Makes the credentials of a secure run in one folder, with OpenSSL's
// library (libcrypto): a certificate authority, and per role a key, a
// certificate signed by the CA and signed permissions; plus the signed
// governance. The library rather than the openssl command, so that
// every error comes back with OpenSSL's reason, nothing is parsed from
// another program's output, and a certificate's validity window can be set
// exactly (a test makes an expired one).
//
// Folder layout (components/dds/security_properties.h reads it):
//   ca.pem, ca.key              the CA (identity and permissions CA); ca.key 0600
//   governance.xml, .p7s        the governance and its S/MIME signature by the CA
//   <role>/cert.pem, key.pem    the role's certificate and private key (0600)
//   <role>/permissions.xml, .p7s
// Keys are ECDSA P-256, signatures SHA-256 (what builtin.PKI-DH accepts).

#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "scenarios/security/security_documents.h"

namespace plume::scenarios::security {

struct Validity {
  std::int64_t not_before_offset_s = -3600;          // from now; an hour back for clock skew
  std::int64_t not_after_offset_s = 365LL * 86400;   // from now
};

// The roles of a scenario's runs: the world, the scorer, each vehicle, and
// any extra vehicle ids (external ones) and observers.
std::vector<Role> scenario_roles(const Scenario& scenario, const std::vector<std::string>& extra_vehicles = {},
                                 const std::vector<std::string>& extra_observers = {});

// Creates `dir` and its CA if it has none (an existing CA is kept, so a
// second run adds or renews identities that the first run's peers trust),
// writes the governance, and issues every role. Throws std::runtime_error
// naming the file and OpenSSL's reason.
void make_keys(const std::string& dir, const std::vector<Role>& roles, const GovernanceOptions& governance,
               const Validity& validity = {});

// Issues (or re-issues) one role with the CA in `dir`.
void issue_identity(const std::string& dir, const Role& role, const Validity& validity = {});

}  // namespace plume::scenarios::security
