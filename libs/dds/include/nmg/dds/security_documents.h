#pragma once
// The DDS-Security documents of a secure run as text (docs/security.md): the
// governance document (one per run) and one permissions document per process.
// Pure: the launcher signs and writes them (launcher/security_material.h).
#include <string>

#include "nmg/core/process_id.h"
#include "nmg/dds/topic_grants.h"

namespace nmg::dds {

// The certificate subject of a process: "CN=agent3,O=NMG" in RFC 2253 order,
// the order Fast DDS 2.9 compares a permissions grant's subject_name in; and
// the same name as openssl's -subj takes it ("/O=NMG/CN=agent3").
std::string subject_name(ProcessId who);
std::string openssl_subject(ProcessId who);

// The governance of the run's domain: no unauthenticated participants, join
// access control, read and write access control on every topic, discovery,
// liveliness and data encrypted, submessages signed.
std::string governance_xml(int domain_id);

// Validity as the permissions document writes it: "2026-12-18T02:00:00" (UTC).
struct Validity {
  std::string not_before, not_after;
};

// One grant for `who` on the run's domain: exactly the topics of `grant`,
// everything else denied.
std::string permissions_xml(ProcessId who, const TopicGrant& grant, int domain_id, const Validity& validity);

}  // namespace nmg::dds
