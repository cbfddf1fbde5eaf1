#include "nmg/dds/security_documents.h"

#include <sstream>
#include <vector>

namespace nmg::dds {

namespace {

const char* const kHeader = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                            "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n";

void topics(std::ostringstream& x, const char* tag, const std::vector<std::string>& names) {
  if (names.empty()) return;  // an empty <topics> would be a schema error: no rule at all
  x << "        <" << tag << ">\n          <topics>\n";
  for (const auto& n : names) x << "            <topic>" << n << "</topic>\n";
  x << "          </topics>\n        </" << tag << ">\n";
}

}  // namespace

std::string subject_name(ProcessId who) { return "CN=" + to_string(who) + ",O=NMG"; }
std::string openssl_subject(ProcessId who) { return "/O=NMG/CN=" + to_string(who); }

std::string governance_xml(int domain_id) {
  std::ostringstream x;
  x << kHeader
    << "     xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
    << "  <domain_access_rules>\n"
    << "    <domain_rule>\n"
    << "      <domains><id>" << domain_id << "</id></domains>\n"
    // Read by Fast DDS 2.9.1 but not acted on before 2.9.2 (brief section 7):
    // false, and the tests show an unauthenticated intruder is refused anyway.
    << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
    << "      <enable_join_access_control>true</enable_join_access_control>\n"
    << "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
    << "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
    // Whole RTPS messages are not protected again: the submessages already are.
    << "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
    << "      <topic_access_rules>\n"
    << "        <topic_rule>\n"
    << "          <topic_expression>*</topic_expression>\n"
    << "          <enable_discovery_protection>true</enable_discovery_protection>\n"
    << "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
    << "          <enable_read_access_control>true</enable_read_access_control>\n"
    << "          <enable_write_access_control>true</enable_write_access_control>\n"
    // SIGN: heartbeats, acknacks and gaps carry a MAC, so nobody without the
    // keys can make a reader skip or re-request samples; the data itself is
    // encrypted (AES-GCM, which also authenticates it).
    << "          <metadata_protection_kind>SIGN</metadata_protection_kind>\n"
    << "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
    << "        </topic_rule>\n"
    << "      </topic_access_rules>\n"
    << "    </domain_rule>\n"
    << "  </domain_access_rules>\n"
    << "</dds>\n";
  return x.str();
}

std::string permissions_xml(ProcessId who, const TopicGrant& grant, int domain_id, const Validity& validity) {
  std::ostringstream x;
  x << kHeader
    << "     xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
    << "  <permissions>\n"
    << "    <grant name=\"" << to_string(who) << "\">\n"
    << "      <subject_name>" << subject_name(who) << "</subject_name>\n"
    << "      <validity>\n"
    << "        <not_before>" << validity.not_before << "</not_before>\n"
    << "        <not_after>" << validity.not_after << "</not_after>\n"
    << "      </validity>\n"
    << "      <allow_rule>\n"
    << "        <domains><id>" << domain_id << "</id></domains>\n";
  topics(x, "publish", grant.publish);
  topics(x, "subscribe", grant.subscribe);
  x << "      </allow_rule>\n"
    << "      <default>DENY</default>\n"
    << "    </grant>\n"
    << "  </permissions>\n"
    << "</dds>\n";
  return x.str();
}

}  // namespace nmg::dds
