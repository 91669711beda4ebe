#include "scenarios/security/key_maker.h"

#include <fcntl.h>
#include "components/dds/openssl_owned.h"
#include "components/dds/pem_certificate.h"
#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace plume::scenarios::security {

namespace fs = std::filesystem;

namespace {

template <class T>
using Owned = components::dds::OpenSslOwned<T>;

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what + ": " + components::dds::openssl_reason());
}

// Private keys are created 0600, before a byte is written.
void write_private_key(const fs::path& path, EVP_PKEY* key) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (fd < 0) throw std::runtime_error("cannot create " + path.string());
  FILE* f = fdopen(fd, "w");
  const bool ok = f && PEM_write_PrivateKey(f, key, nullptr, nullptr, 0, nullptr, nullptr) == 1;
  if (f) std::fclose(f);
  if (!ok) fail("cannot write the private key " + path.string());
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void write_cert(const fs::path& path, X509* cert) {
  Owned<BIO> out(BIO_new_file(path.c_str(), "w"));
  if (!out || PEM_write_bio_X509(out.get(), cert) != 1) fail("cannot write the certificate " + path.string());
}

Owned<EVP_PKEY> new_key() {
  Owned<EVP_PKEY> key(EVP_EC_gen("P-256"));
  if (!key) fail("cannot generate an ECDSA P-256 key");
  return key;
}

Owned<EVP_PKEY> read_key(const fs::path& path) {
  Owned<BIO> in(BIO_new_file(path.c_str(), "r"));
  if (!in) fail("cannot open " + path.string());
  Owned<EVP_PKEY> key(PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, nullptr));
  if (!key) fail("cannot read the private key " + path.string());
  return key;
}

Owned<X509> read_cert(const fs::path& path) { return components::dds::read_pem_certificate(path); }

// RFC 5280 v3 certificate for `cn`, signed by (issuer, issuer_key), or self-signed when issuer is null.
Owned<X509> new_cert(const std::string& cn, EVP_PKEY* key, X509* issuer, EVP_PKEY* issuer_key, const Validity& v,
                     bool is_ca) {
  Owned<X509> cert(X509_new());
  if (!cert) fail("cannot allocate a certificate");
  X509_set_version(cert.get(), 2);
  Owned<BIGNUM> serial(BN_new());
  if (!serial || BN_rand(serial.get(), 63, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) != 1 ||
      !BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(cert.get()))) {
    fail("cannot draw a certificate serial number");
  }
  X509_gmtime_adj(X509_getm_notBefore(cert.get()), static_cast<long>(v.not_before_offset_s));
  X509_gmtime_adj(X509_getm_notAfter(cert.get()), static_cast<long>(v.not_after_offset_s));
  X509_set_pubkey(cert.get(), key);
  // O, then CN: RFC 2253 writes the RDNs last first, so the subject reads
  // "CN=<role>,O=plume-swarm" as subject_name() and the permissions say.
  X509_NAME* name = X509_get_subject_name(cert.get());
  X509_NAME_add_entry_by_txt(name, "O", MBSTRING_ASC, reinterpret_cast<const unsigned char*>("plume-swarm"), -1, -1,
                             0);
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC, reinterpret_cast<const unsigned char*>(cn.c_str()), -1, -1, 0);
  X509_set_issuer_name(cert.get(), issuer ? X509_get_subject_name(issuer) : name);
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer ? issuer : cert.get(), cert.get(), nullptr, nullptr, 0);
  const auto add = [&](int nid, const char* value) {
    X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
    if (!ext || X509_add_ext(cert.get(), ext, -1) != 1) fail(std::string("cannot add certificate extension ") + value);
    X509_EXTENSION_free(ext);
  };
  add(NID_basic_constraints, is_ca ? "critical,CA:TRUE" : "critical,CA:FALSE");
  // The CA also signs the governance and permissions documents (S/MIME), so
  // it needs digitalSignature besides certificate signing.
  add(NID_key_usage, is_ca ? "critical,digitalSignature,keyCertSign,cRLSign" : "critical,digitalSignature,keyAgreement");
  if (X509_sign(cert.get(), issuer_key ? issuer_key : key, EVP_sha256()) == 0) fail("cannot sign the certificate of " + cn);
  return cert;
}

// S/MIME, detached, text mode: what builtin.Access-Permissions verifies.
void write_signed(const fs::path& path, const std::string& text, X509* ca, EVP_PKEY* ca_key) {
  Owned<BIO> in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Owned<PKCS7> p7(PKCS7_sign(ca, ca_key, nullptr, in.get(), flags));
  if (!p7) fail("cannot sign " + path.string());
  Owned<BIO> out(BIO_new_file(path.c_str(), "w"));
  if (!out || SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags) != 1) fail("cannot write " + path.string());
}

// "YYYY-MM-DDThh:mm:ss", UTC, `offset_s` from now.
std::string xml_time(std::int64_t offset_s) {
  const std::time_t t = std::time(nullptr) + static_cast<std::time_t>(offset_s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

struct Ca {
  Owned<X509> cert;
  Owned<EVP_PKEY> key;
};

Ca load_ca(const fs::path& dir) { return {read_cert(dir / "ca.pem"), read_key(dir / "ca.key")}; }

}  // namespace

std::vector<Role> scenario_roles(const Scenario& scenario, const std::vector<std::string>& extra_vehicles,
                                 const std::vector<std::string>& extra_observers) {
  std::vector<Role> roles{{"world", RoleKind::kWorld}, {"scorer", RoleKind::kObserver}};
  for (const auto& v : scenario.vehicles) roles.push_back({v.id, RoleKind::kVehicle});
  for (const auto& id : extra_vehicles) roles.push_back({id, RoleKind::kVehicle});
  for (const auto& name : extra_observers) roles.push_back({name, RoleKind::kObserver});
  return roles;
}

void issue_identity(const std::string& dir, const Role& role, const Validity& validity) {
  const fs::path root(dir);
  Ca ca = load_ca(root);
  const fs::path role_dir = root / role.name;
  fs::create_directories(role_dir);
  Owned<EVP_PKEY> key = new_key();
  Owned<X509> cert = new_cert(role.name, key.get(), ca.cert.get(), ca.key.get(), validity, false);
  write_private_key(role_dir / "key.pem", key.get());
  write_cert(role_dir / "cert.pem", cert.get());
  const std::string permissions =
      permissions_xml(role, xml_time(validity.not_before_offset_s), xml_time(validity.not_after_offset_s));
  write_text(role_dir / "permissions.xml", permissions);
  write_signed(role_dir / "permissions.p7s", permissions, ca.cert.get(), ca.key.get());
}

void make_keys(const std::string& dir, const std::vector<Role>& roles, const GovernanceOptions& governance,
               const Validity& validity) {
  const fs::path root(dir);
  fs::create_directories(root);
  if (!fs::exists(root / "ca.key")) {
    Validity ca_validity = validity;
    ca_validity.not_after_offset_s = std::max<std::int64_t>(validity.not_after_offset_s, 10LL * 365 * 86400);
    Owned<EVP_PKEY> key = new_key();
    Owned<X509> cert = new_cert("plume-swarm CA", key.get(), nullptr, nullptr, ca_validity, true);
    write_private_key(root / "ca.key", key.get());
    write_cert(root / "ca.pem", cert.get());
  }
  Ca ca = load_ca(root);
  const std::string text = governance_xml(governance);
  write_text(root / "governance.xml", text);
  write_signed(root / "governance.p7s", text, ca.cert.get(), ca.key.get());
  for (const auto& role : roles) issue_identity(dir, role, validity);
}

}  // namespace plume::scenarios::security
