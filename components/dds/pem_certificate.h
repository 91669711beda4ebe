#pragma once
// Reading a PEM certificate, and OpenSSL's own reasons for a failure: shared
// by the credential checks here (security_properties.cpp) and the key maker
// (scenarios/security/key_maker.cpp).

#include <filesystem>
#include <string>

#include "components/dds/openssl_owned.h"

namespace plume::components::dds {

// OpenSSL's queued errors, oldest first, joined by "; " (the queue is emptied).
std::string openssl_reason();

// Throws std::runtime_error naming the file: missing, or not a PEM certificate (with OpenSSL's reason).
OpenSslOwned<X509> read_pem_certificate(const std::filesystem::path& path);

}  // namespace plume::components::dds
