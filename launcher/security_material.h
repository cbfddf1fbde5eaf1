#pragma once
// A secure run's security folder (docs/security.md), made at the run's start
// with the openssl command-line tool: a fresh CA (ECDSA P-256, SHA-256), one
// identity per process signed by it, the governance document and one
// permissions document per process, signed by the CA as S/MIME (`-text`,
// which Fast DDS 2.9.1 requires).
//
// The CA's private key is deleted as soon as everything is signed; the
// processes' keys (in private/) when this object goes, at the end of the run.
// The certificates and signed documents stay with the results: they are
// public and record who was allowed what.
#include <string>

#include "nmg/dds/participant_security.h"
#include "nmg/scenario/scenario.h"

namespace nmg::launcher {

class SecurityMaterial {
 public:
  // Makes everything in `dir` (an earlier run's folder is removed first) for
  // the scenario's processes on `domain_id`. Throws std::runtime_error with
  // openssl's message if a step fails.
  SecurityMaterial(const std::string& dir, const Scenario& s, int domain_id);
  ~SecurityMaterial();  // removes private/: no private key outlives the run
  SecurityMaterial(const SecurityMaterial&) = delete;
  SecurityMaterial& operator=(const SecurityMaterial&) = delete;

  const std::string& dir() const { return dir_; }
  dds::SecurityFiles files_of(ProcessId who) const { return dds::security_files(dir_, who); }
  // Wall time the openssl steps took.
  double seconds_taken() const { return seconds_; }

 private:
  void make(const Scenario& s, int domain_id);

  std::string dir_;
  double seconds_ = 0.0;
};

}  // namespace nmg::launcher
