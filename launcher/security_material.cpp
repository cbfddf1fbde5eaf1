#include "security_material.h"

#include <chrono>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <vector>

#include "nmg/dds/security_documents.h"
#include "nmg/dds/topic_grants.h"

extern char** environ;

namespace nmg::launcher {

namespace fs = std::filesystem;

namespace {

// Leaf certificates may not sign others. The CA signs the certificates and,
// as permissions CA, the S/MIME documents (digitalSignature: S/MIME verification
// checks the signer's key usage).
const char* const kOpensslConfig =
    "[req]\n"
    "distinguished_name = dn\n"
    "[dn]\n"
    "[ca]\n"
    "basicConstraints = critical, CA:TRUE\n"
    "keyUsage = critical, keyCertSign, cRLSign, digitalSignature\n"
    "subjectKeyIdentifier = hash\n"
    "[identity]\n"
    "basicConstraints = critical, CA:FALSE\n"
    "keyUsage = critical, digitalSignature, keyAgreement\n";

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// `openssl args...` started, its output appended to `log`.
struct OpensslStep {
  std::string what;
  pid_t pid;
};

// Debian's (package openssl), not whatever a PATH puts first: a version
// manager's shim there (pyenv's, seen here) costs 50 ms per call.
std::string openssl_path() {
  static const std::string path = fs::exists("/usr/bin/openssl") ? "/usr/bin/openssl" : "openssl";
  return path;
}

OpensslStep start_openssl(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv{openssl_path()};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv.front().c_str(), &actions, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start openssl (package openssl, scripts/install_deps.sh)");
  return {args.front(), pid};
}

// Waits for every step (none is left running); throws with the log if one failed.
void finish(const std::vector<OpensslStep>& steps, const std::string& log) {
  std::string failed;
  for (const auto& s : steps) {
    int status = 0;
    waitpid(s.pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) failed = s.what;
  }
  if (!failed.empty()) {
    throw std::runtime_error("openssl " + failed + " failed making the run's security folder: " + text_of(log));
  }
}

std::string utc_text(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

SecurityMaterial::SecurityMaterial(const std::string& dir, const Scenario& s, int domain_id)
    : dir_(fs::absolute(dir).lexically_normal().string()) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    make(s, domain_id);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(dir_ + "/private", ec);  // no key of a failed start stays either
    throw;
  }
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void SecurityMaterial::make(const Scenario& s, int domain_id) {
  fs::remove_all(dir_);
  const std::string priv = dir_ + "/private";
  fs::create_directories(priv);
  fs::permissions(priv, fs::perms::owner_all, fs::perm_options::replace);
  const std::string log = priv + "/openssl.log", cnf = priv + "/openssl.cnf";
  write_text(cnf, kOpensslConfig);
  const std::string days = std::to_string(s.security.validity_days);
  const std::string ca = dir_ + "/ca.cert.pem", ca_key = priv + "/ca.key.pem";
  // ECDSA on prime256v1 with SHA-256: what Fast DDS 2.9.1's PKI-DH takes.
  const std::vector<std::string> new_p256_key{"-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"};
  auto req = [&](std::vector<std::string> extra) {
    std::vector<std::string> a{"req", "-x509", "-config", cnf, "-sha256", "-days", days};
    a.insert(a.end(), new_p256_key.begin(), new_p256_key.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return start_openssl(a, log);
  };
  finish({req({"-extensions", "ca", "-subj", "/O=NMG/CN=NMG run CA", "-keyout", ca_key, "-out", ca})}, log);
  // The unsigned text stays in private/ (removed with it); -text: Fast DDS 2.9.1 verifies with PKCS7_TEXT.
  auto sign = [&](const std::string& name, const std::string& text, const std::string& out) {
    const std::string plain = priv + "/" + name + ".xml";
    write_text(plain, text);
    return start_openssl({"smime", "-sign", "-text", "-in", plain, "-out", out, "-signer", ca, "-inkey", ca_key}, log);
  };
  // Valid from an hour back: permissions are checked against each host's clock.
  const auto now = std::chrono::system_clock::now();
  const dds::Validity validity{utc_text(now - std::chrono::hours(1)),
                               utc_text(now + std::chrono::hours(24) * s.security.validity_days)};
  // The steps of different processes are independent: all at once.
  std::vector<OpensslStep> steps{sign("governance", dds::governance_xml(domain_id), dir_ + "/governance.p7s")};
  for (const ProcessId who : dds::run_members(s)) {
    const dds::SecurityFiles f = files_of(who);
    steps.push_back(req({"-extensions", "identity", "-subj", dds::openssl_subject(who), "-CA", ca, "-CAkey", ca_key,
                         "-keyout", f.private_key, "-out", f.certificate}));
    steps.push_back(sign(to_string(who) + ".permissions",
                         dds::permissions_xml(who, dds::topic_grant(s, who), domain_id, validity), f.permissions));
  }
  finish(steps, log);  // openssl writes the keys owner-only, in an owner-only folder
  // Nothing is signed after the start: the CA's key goes now.
  fs::remove(ca_key);
}

SecurityMaterial::~SecurityMaterial() {
  std::error_code ec;
  fs::remove_all(dir_ + "/private", ec);
}

}  // namespace nmg::launcher
