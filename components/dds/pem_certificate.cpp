#include "components/dds/pem_certificate.h"

#include <openssl/err.h>
#include <openssl/pem.h>

#include <stdexcept>

namespace plume::components::dds {

std::string openssl_reason() {
  std::string reason;
  while (const unsigned long e = ERR_get_error()) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    reason += std::string(reason.empty() ? "" : "; ") + buf;
  }
  return reason.empty() ? "unknown OpenSSL error" : reason;
}

OpenSslOwned<X509> read_pem_certificate(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("security: " + path.string() + " is missing (make the folder with `plume keys`)");
  }
  OpenSslOwned<BIO> in(BIO_new_file(path.c_str(), "r"));
  OpenSslOwned<X509> cert(in ? PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!cert) throw std::runtime_error("security: " + path.string() + " is not a PEM certificate: " + openssl_reason());
  return cert;
}

}  // namespace plume::components::dds
