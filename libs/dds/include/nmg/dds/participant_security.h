#pragma once
// A participant's DDS-Security files and QoS properties (docs/security.md).
// The launcher writes the files into the run's security folder
// (launcher/security_material.h); every process finds its own there by name.
#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "nmg/core/process_id.h"

namespace nmg::dds {

struct SecurityFiles {
  std::string ca;           // the run's CA certificate: identities and permissions
  std::string certificate;  // the process's identity certificate
  std::string private_key;  // its private key (private/, removed at the end of the run)
  std::string governance;   // signed by the CA (S/MIME)
  std::string permissions;  // the process's, signed by the CA (S/MIME)
};

// The files of `who` in the security folder `dir`.
SecurityFiles security_files(const std::string& dir, ProcessId who);

// Throws InputError naming the file when one is missing, or when a signed
// document does not verify against the CA (tampered, or signed by another
// CA): Fast DDS would only refuse to create the participant, without saying
// which file.
void check_security_files(const SecurityFiles& f);

// The built-in plugins (PKI-DH, Access-Permissions, AES-GCM-GMAC) with the files.
void add_security_properties(eprosima::fastdds::dds::DomainParticipantQos& q, const SecurityFiles& f);

}  // namespace nmg::dds
