#include "components/dds/security_properties.h"

#include <fastdds/rtps/attributes/PropertyPolicy.h>
#include "components/dds/openssl_owned.h"
#include "components/dds/pem_certificate.h"
#include <openssl/bio.h>
#include <openssl/crypto.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

namespace plume::components::dds {

namespace fs = std::filesystem;

namespace {

template <class T>
using Owned = OpenSslOwned<T>;

fs::path existing(const fs::path& p) {
  if (!fs::is_regular_file(p)) {
    throw std::runtime_error("security: " + p.string() + " is missing (make the folder with `plume keys`)");
  }
  return p;
}

Owned<X509> read_cert(const fs::path& path) { return read_pem_certificate(path); }

std::string asn1_time(const ASN1_TIME* t) {
  Owned<BIO> mem(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(mem.get(), t);
  char* data = nullptr;
  const long n = BIO_get_mem_data(mem.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

// The certificate chains to the CA and is valid now.
void verify_certificate(const fs::path& cert_path, X509* ca) {
  Owned<X509> cert = read_cert(cert_path);
  Owned<X509_STORE> store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  Owned<X509_STORE_CTX> ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
  if (X509_verify_cert(ctx.get()) == 1) return;
  const int err = X509_STORE_CTX_get_error(ctx.get());
  std::string why = X509_verify_cert_error_string(err);
  if (err == X509_V_ERR_CERT_HAS_EXPIRED) why += " on " + asn1_time(X509_get0_notAfter(cert.get()));
  if (err == X509_V_ERR_CERT_NOT_YET_VALID) why += ": valid from " + asn1_time(X509_get0_notBefore(cert.get()));
  if (err == X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY || err == X509_V_ERR_CERT_SIGNATURE_FAILURE ||
      err == X509_V_ERR_UNABLE_TO_VERIFY_LEAF_SIGNATURE) {
    why += ": it was not issued by this folder's CA";
  }
  throw std::runtime_error("security: certificate " + cert_path.string() + " refused: " + why);
}

// An S/MIME document signed by the CA (the governance, a permissions file).
void verify_signed(const fs::path& path, X509* ca) {
  Owned<BIO> in(BIO_new_file(existing(path).c_str(), "r"));
  BIO* content = nullptr;
  Owned<PKCS7> p7(in ? SMIME_read_PKCS7(in.get(), &content) : nullptr);
  Owned<BIO> content_owner(content);
  if (!p7) throw std::runtime_error("security: " + path.string() + " is not an S/MIME document: " + openssl_reason());
  Owned<X509_STORE> store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  Owned<BIO> out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    throw std::runtime_error("security: the signature of " + path.string() +
                             " does not verify against this folder's CA: " + openssl_reason());
  }
}

struct Files {
  fs::path ca, cert, key, governance, permissions;
};

Files files_of(const DdsSecurity& s) {
  const fs::path root(s.dir);
  const fs::path mine = root / s.identity;
  return {root / "ca.pem", mine / "cert.pem", mine / "key.pem", root / "governance.p7s", mine / "permissions.p7s"};
}

}  // namespace

void check_credentials(const DdsSecurity& s) {
  // Fast DDS's receive threads keep decrypting until the process is gone,
  // and the participant lives as long as the process (participant_pool.h):
  // OpenSSL's own at-exit cleanup would free its locks under them (a crash
  // at exit). The first OpenSSL call of the process says not to register it.
  OPENSSL_init_crypto(OPENSSL_INIT_NO_ATEXIT, nullptr);
  if (s.identity.empty()) throw std::logic_error("security: no identity given for " + s.dir);
  if (!fs::is_directory(s.dir)) throw std::runtime_error("security: " + s.dir + " is not a folder of credentials");
  const Files f = files_of(s);
  if (!fs::is_directory(fs::path(s.dir) / s.identity)) {
    throw std::runtime_error("security: " + s.dir + " has no identity '" + s.identity +
                             "' (make it with `plume keys`)");
  }
  Owned<X509> ca = read_cert(f.ca);
  verify_certificate(f.cert, ca.get());
  existing(f.key);
  verify_signed(f.governance, ca.get());
  verify_signed(f.permissions, ca.get());
}

void add_security_properties(const DdsSecurity& s, eprosima::fastrtps::rtps::PropertyPolicy& policy) {
  check_credentials(s);
  const Files f = files_of(s);
  const auto file = [](const fs::path& p) { return "file://" + fs::absolute(p).string(); };
  auto& props = policy.properties();
  props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file(f.ca));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(f.cert));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file(f.key));
  props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", file(f.ca));
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", file(f.governance));
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", file(f.permissions));
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace plume::components::dds
