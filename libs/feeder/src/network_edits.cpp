#include "nmg/feeder/network_edits.hpp"

#include <algorithm>
#include <stdexcept>

#include "nmg/feeder/describe_network.hpp"

namespace nmg::feeder {
namespace {

using network::to_lower;

network::Line& line_named(network::Network& net, const std::string& name) {
  network::Line* l = net.find_line(name);
  if (l == nullptr) throw std::invalid_argument("line." + to_lower(name) + ": no such line in the network");
  return *l;
}

// How many elements other than `except` touch `bus`.
int uses_of_bus(const network::Network& net, const std::string& bus, const network::Line* except) {
  int uses = 0;
  for (const network::Line& l : net.lines)
    if (&l != except && (l.from.bus == bus || l.to.bus == bus)) ++uses;
  for (const network::Transformer& t : net.transformers)
    for (const network::Winding& w : t.windings) uses += w.terminal.bus == bus ? 1 : 0;
  for (const network::Load& l : net.loads) uses += l.bus == bus ? 1 : 0;
  for (const network::Capacitor& c : net.capacitors) uses += c.bus == bus ? 1 : 0;
  for (const network::VoltageSource& s : net.sources) uses += s.terminal.bus == bus ? 1 : 0;
  return uses;
}

}  // namespace

std::string insert_series_breaker(network::Network& net, const std::string& line, const std::string& breaker,
                                  const std::string& at_bus, double closed_r_ohm, bool closed) {
  const std::string name = to_lower(breaker), bus = to_lower(at_bus);
  if (net.find_line(name) != nullptr) throw std::invalid_argument("line." + name + ": exists already");
  if (net.find_bus(name) != nullptr) throw std::invalid_argument("line." + name + ": a bus of that name exists already");
  network::Line& host = line_named(net, line);
  network::Terminal& end = host.from.bus == bus ? host.from : host.to;
  if (end.bus != bus) {
    throw std::invalid_argument("line." + host.name + ": does not end on bus " + bus + " (it joins " + host.from.bus +
                                " and " + host.to.bus + ")");
  }
  const network::Bus* at = net.find_bus(bus);
  network::Bus mid{name, end.nodes, at->base_kv_ll};
  std::sort(mid.nodes.begin(), mid.nodes.end());

  network::Line brk;
  brk.name = name;
  brk.phases = host.phases;
  brk.from = end;
  brk.to = {name, end.nodes};
  brk.r_ohm = closed_r_ohm * Eigen::MatrixXd::Identity(host.phases, host.phases);
  brk.x_ohm = Eigen::MatrixXd::Zero(host.phases, host.phases);
  brk.c_farad = Eigen::MatrixXd::Zero(host.phases, host.phases);
  brk.is_switch = true;
  brk.closed = closed;
  end.bus = name;  // the host line now starts at the new bus
  net.buses.push_back(std::move(mid));
  net.lines.push_back(std::move(brk));
  return name;
}

void set_switch_closed(network::Network& net, const std::string& line, bool closed) {
  network::Line& l = line_named(net, line);
  if (!is_switch_line(l)) throw std::invalid_argument("line." + l.name + ": is not a switch line");
  l.closed = closed;
}

void land_tie_on_bus(network::Network& net, const std::string& line, const std::string& bus) {
  const std::string target = to_lower(bus);
  network::Line& l = line_named(net, line);
  if (l.from.bus == target || l.to.bus == target) return;
  network::Terminal& end = l.to.bus == target + "_open" ? l.to : l.from;
  if (end.bus != target + "_open") {
    throw std::invalid_argument("line." + l.name + ": ends on neither " + target + " nor a dummy bus " + target + "_open");
  }
  if (uses_of_bus(net, end.bus, &l) != 0) {
    throw std::invalid_argument("line." + l.name + ": bus " + end.bus + " is not a dummy (other elements use it)");
  }
  const network::Bus* real = net.find_bus(target);
  if (real == nullptr) throw std::invalid_argument("line." + l.name + ": no bus " + target + " to land on");
  for (int node : end.nodes)
    if (node != 0 && std::find(real->nodes.begin(), real->nodes.end(), node) == real->nodes.end()) {
      throw std::invalid_argument("line." + l.name + ": bus " + target + " has no node " + std::to_string(node));
    }
  const std::string dummy = end.bus;
  end.bus = target;
  std::erase_if(net.buses, [&](const network::Bus& b) { return b.name == dummy; });
}

}  // namespace nmg::feeder
