#include "wire_rules.h"

#include <cmath>
#include <stdexcept>

namespace nmg::launcher {

namespace {

// "counter drop" for a cut, else for the random share of packets.
std::string verdict(double loss) {
  const long n = std::lround(loss * kLossResolution);
  if (n >= kLossResolution) return "counter drop";
  return "numgen random mod " + std::to_string(kLossResolution) + " < " + std::to_string(n) + " counter drop";
}

const std::string& address_of(const HostPlan& p, ProcessId who) {
  return p.at(who).address;
}

}  // namespace

long dropped_packets(const std::string& nft_list_text) {
  const std::string key = "counter packets ";
  long total = 0;
  for (std::size_t at = nft_list_text.find(key); at != std::string::npos; at = nft_list_text.find(key, at + 1)) {
    total += std::stol(nft_list_text.substr(at + key.size()));
  }
  return total;
}

std::string wire_table(const HostPlan& p) { return p.prefix + "_wire"; }

std::vector<WireFaultConfig> wire_faults_at(const std::vector<WireFaultConfig>& all, ProcessId who, SimTimeNs t) {
  std::vector<WireFaultConfig> out;
  for (const auto& f : all) {
    if (f.from == who && f.window.contains(t)) out.push_back(f);
  }
  return out;
}

std::string wire_ruleset(const HostPlan& p, const std::vector<WireFaultConfig>& active) {
  const std::string table = "table inet " + wire_table(p);
  // Declaring the table first makes the delete valid whether it exists or not.
  std::string text = table + "\ndelete " + table + "\n";
  if (active.empty()) return text;
  std::string out, in;
  for (const auto& f : active) {
    if (f.to) {
      out += "    ip daddr " + address_of(p, *f.to) + " " + verdict(f.loss) + "\n";
    } else {
      out += "    " + verdict(f.loss) + "\n";
      in += "    " + verdict(f.loss) + "\n";
    }
  }
  text += table + " {\n";
  text += "  chain out {\n    type filter hook output priority 0; policy accept;\n" + out + "  }\n";
  text += "  chain in {\n    type filter hook input priority 0; policy accept;\n" + in + "  }\n";
  return text + "}\n";
}

}  // namespace nmg::launcher
