#include "nmg/dds/participant_security.h"

#include <filesystem>
#include <memory>

#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>

#include "nmg/core/input_error.h"

namespace nmg::dds {

namespace {

template <class T, void (*Free)(T*)>
struct Freer {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Freer<BIO, BIO_free_all>>;
using Pkcs7 = std::unique_ptr<PKCS7, Freer<PKCS7, PKCS7_free>>;
using Store = std::unique_ptr<X509_STORE, Freer<X509_STORE, X509_STORE_free>>;
using Cert = std::unique_ptr<X509, Freer<X509, X509_free>>;

std::string openssl_error() {
  const unsigned long e = ERR_get_error();
  ERR_clear_error();
  if (e == 0) return "no detail";
  char buf[256];
  ERR_error_string_n(e, buf, sizeof buf);
  return buf;
}

// As Fast DDS 2.9.1 checks a governance or permissions document
// (PKCS7_verify with PKCS7_TEXT against the permissions CA).
void verify_signed(const std::string& document, const std::string& ca_path) {
  Bio ca_bio(BIO_new_file(ca_path.c_str(), "r"));
  Cert ca(ca_bio ? PEM_read_bio_X509(ca_bio.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!ca) throw InputError(ca_path, "certificate", "not a PEM certificate: " + openssl_error());
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca.get());
  Bio in(BIO_new_file(document.c_str(), "r"));
  BIO* content = nullptr;
  Pkcs7 p7(in ? SMIME_read_PKCS7(in.get(), &content) : nullptr);
  Bio content_owner(content);
  if (!p7) throw InputError(document, "S/MIME", "not an S/MIME signed document: " + openssl_error());
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    throw InputError(document, "signature",
                     "does not verify against the run's CA " + ca_path + " (tampered, or signed by another CA): " +
                         openssl_error());
  }
}

}  // namespace

SecurityFiles security_files(const std::string& dir, ProcessId who) {
  const std::string name = to_string(who);
  return {dir + "/ca.cert.pem", dir + "/" + name + ".cert.pem", dir + "/private/" + name + ".key.pem",
          dir + "/governance.p7s", dir + "/" + name + ".permissions.p7s"};
}

void check_security_files(const SecurityFiles& f) {
  for (const auto* p : {&f.ca, &f.certificate, &f.private_key, &f.governance, &f.permissions}) {
    if (!std::filesystem::is_regular_file(*p)) {
      throw InputError(*p, "security", "missing (the launcher makes it at the start of a secure run)");
    }
  }
  verify_signed(f.governance, f.ca);
  verify_signed(f.permissions, f.ca);
}

void add_security_properties(eprosima::fastdds::dds::DomainParticipantQos& q, const SecurityFiles& f) {
  auto& props = q.properties().properties();
  auto add = [&](const std::string& name, const std::string& value) { props.emplace_back(name, value); };
  // Fast DDS 2.9 takes "file://" and a path; absolute, whatever the working folder.
  auto file = [](const std::string& path) { return "file://" + std::filesystem::absolute(path).string(); };
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", file(f.ca));
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(f.certificate));
  add("dds.sec.auth.builtin.PKI-DH.private_key", file(f.private_key));
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", file(f.ca));
  add("dds.sec.access.builtin.Access-Permissions.governance", file(f.governance));
  add("dds.sec.access.builtin.Access-Permissions.permissions", file(f.permissions));
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace nmg::dds
