#include "nmg/scenario/fault_loader.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace nmg {
namespace {

constexpr double kMs = 1.0e6;
constexpr double kS = 1.0e9;

// "agent3" or "relay2", naming a process of this scenario.
ProcessId read_process(const YamlField& f, const Scenario& s) {
  const std::string name = f.as_string();
  const auto number = [&](std::size_t prefix) -> std::uint16_t {
    const std::string digits = name.substr(prefix);
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(), ::isdigit) || digits.size() > 2) return 0;
    return static_cast<std::uint16_t>(std::stoi(digits));
  };
  if (name.rfind("agent", 0) == 0) {
    const auto ids = s.ibr_ids();
    const std::uint16_t id = number(5);
    if (std::find(ids.begin(), ids.end(), id) != ids.end()) return {Role::Agent, id};
  } else if (name.rfind("relay", 0) == 0) {
    const auto ids = s.breaker_ids();
    const std::uint16_t id = number(5);
    if (std::find(ids.begin(), ids.end(), id) != ids.end()) return {Role::Relay, id};
  }
  f.fail("'" + name + "' is not a process of this scenario (agent<ibr id> or relay<breaker id>)");
}

std::uint16_t read_ibr(const YamlField& f, const Scenario& s) {
  const auto ids = s.ibr_ids();
  const auto id = static_cast<std::uint16_t>(f.as_int_in(1, kMaxIds));
  if (std::find(ids.begin(), ids.end(), id) == ids.end()) f.fail("unknown IBR " + std::to_string(id));
  return id;
}

bool comm_neighbours(const Scenario& s, std::uint16_t a, std::uint16_t b) {
  return std::any_of(s.communication.edges.begin(), s.communication.edges.end(), [&](const auto& e) {
    return (e.first == a && e.second == b) || (e.first == b && e.second == a);
  });
}

// A relay reads an IBR when the IBR's microgrid is on one side of its breaker.
bool relay_reads(const Scenario& s, std::uint16_t breaker, std::uint16_t ibr) {
  const auto i = std::find_if(s.ibrs.begin(), s.ibrs.end(), [&](const IbrConfig& c) { return c.id == ibr; });
  const auto b = std::find_if(s.breakers.begin(), s.breakers.end(), [&](const BreakerConfig& c) { return c.id == breaker; });
  return i != s.ibrs.end() && b != s.breakers.end() && (b->mg_a == i->mg || b->mg_b == i->mg);
}

struct Window {
  SimTimeNs at_ns = 0, until_ns = 0;
};

// at_s (and until_s when required) inside the run, until after at.
Window read_window(const YamlField& f, const Scenario& s, bool needs_until) {
  Window w;
  w.at_ns = f.required("at_s").as_duration_ns(kS);
  if (w.at_ns >= s.time.duration_ns) f["at_s"].fail("must be before the end of the run");
  if (!needs_until) {
    if (f["until_s"].present()) f["until_s"].fail("not used by this fault");
    return w;
  }
  w.until_ns = f.required("until_s").as_duration_ns(kS);
  if (w.until_ns <= w.at_ns) f["until_s"].fail("must be after at_s");
  return w;
}

// The directed links of a link or cut fault: {from, to} or {from, to_relay}
// (one direction), or {between: [a, b]} (both directions between two IBRs).
std::vector<LinkFaultConfig> read_links(const YamlField& l, const Scenario& s) {
  l.allow_keys({"from", "to", "to_relay", "between"});
  std::vector<LinkFaultConfig> out;
  const auto agent_link = [&](const YamlField& at, std::uint16_t a, std::uint16_t b) {
    if (!comm_neighbours(s, a, b)) {
      at.fail("IBRs " + std::to_string(a) + " and " + std::to_string(b) + " are not communication neighbours");
    }
    LinkFaultConfig c;
    c.from_ibr = a;
    c.to = ProcessId{Role::Agent, b};
    return c;
  };
  if (l["between"].present()) {
    if (l["from"].present() || l["to"].present() || l["to_relay"].present()) l.fail("'between' stands alone");
    const YamlField pair = l["between"];
    if (pair.size() != 2) pair.fail("must be a pair [ibr_a, ibr_b]");
    const std::uint16_t a = read_ibr(pair.at(0), s), b = read_ibr(pair.at(1), s);
    out.push_back(agent_link(pair, a, b));
    out.push_back(agent_link(pair, b, a));
    return out;
  }
  const std::uint16_t from = read_ibr(l.required("from"), s);
  if (l["to"].present() == l["to_relay"].present()) l.fail("needs exactly one of 'to' (an IBR), 'to_relay' or 'between'");
  if (l["to"].present()) {
    out.push_back(agent_link(l["to"], from, read_ibr(l["to"], s)));
    return out;
  }
  const auto relay = static_cast<std::uint16_t>(l["to_relay"].as_int_in(1, kMaxIds));
  if (!relay_reads(s, relay, from)) {
    l["to_relay"].fail("relay " + std::to_string(relay) + " does not read IBR " + std::to_string(from));
  }
  LinkFaultConfig c;
  c.from_ibr = from;
  c.to = ProcessId{Role::Relay, relay};
  out.push_back(c);
  return out;
}

// "plant", "agent3" or "relay2": the host of a process of this scenario.
ProcessId read_host(const YamlField& f, const Scenario& s) {
  if (f.as_string() == "plant") return {Role::Plant, 0};
  return read_process(f, s);
}

// A link or cut fault with `wire: true` (docs/deployment.md): nftables on the
// test hosts instead of the link model; {host: NAME} is everything in or out
// of one host. No netem here, so no latency on the wire.
void read_wire_fault(const YamlField& f, const OutageWindow& window, Scenario& s) {
  const bool cut = f["cut"].present();
  if (f["latency_ms"].present()) {
    f["latency_ms"].fail("not on the wire: this kernel has no netem; latency stays in the link model");
  }
  if (!cut && !f["loss"].present()) f.fail("a wire link fault needs loss");
  const double loss = cut ? 1.0 : f["loss"].as_double_in(0.0, 1.0);
  const YamlField target = f[cut ? "cut" : "link"];
  if (target["host"].present()) {
    target.allow_keys({"host"});
    s.faults.wire.push_back({read_host(target["host"], s), std::nullopt, window, loss});
    return;
  }
  for (const LinkFaultConfig& c : read_links(target, s)) {
    s.faults.wire.push_back({ProcessId{Role::Agent, c.from_ibr}, c.to, window, loss});
  }
}

void read_short_phases(const YamlField& f, ShortCircuitConfig& c) {
  if (const std::string problem = parse_phases(f.as_string(), c); !problem.empty()) f.fail(problem);
}

std::string lower_case(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return text;
}

// {short: {bus: "60", phases: abg, r_ohm: 0.01, r_ground_ohm: 0.1}, at_s: 8.0, until_s: 8.1}.
// The bus and its phases are checked against the feeder with the plant (model_checks).
void read_short(const YamlField& f, const Window& w, std::size_t index, Scenario& s) {
  const YamlField sc = f["short"];
  sc.allow_keys({"bus", "phases", "r_ohm", "r_ground_ohm"});
  ShortCircuitConfig c;
  c.fault_index = index;
  c.bus = lower_case(sc.required("bus").as_string());
  read_short_phases(sc.required("phases"), c);
  c.r_ohm = sc["r_ohm"].present() ? sc["r_ohm"].as_double_in(0.0, 1.0e6) : 0.0;
  if (sc["r_ground_ohm"].present()) {
    if (!c.grounded) sc["r_ground_ohm"].fail("not used by a fault without g");
    c.r_ground_ohm = sc["r_ground_ohm"].as_double_in(0.0, 1.0e6);
  }
  c.window = {w.at_ns, w.until_ns};
  for (const ShortCircuitConfig& other : s.faults.shorts) {
    if (other.bus == c.bus && other.window.start_ns < c.window.end_ns && c.window.start_ns < other.window.end_ns)
      f["at_s"].fail("overlaps the short at bus " + c.bus + " of faults[" + std::to_string(other.fault_index) + "]");
  }
  s.faults.shorts.push_back(c);
}

// {falsify: agent4, at_s: 6, until_s: 9, field: omega_secondary, offset: 0.5}, or
// scale: 2, replay_from_s: 2 or freeze: true in place of offset (docs/attacks.md).
void read_attack(const YamlField& f, const Window& w, Scenario& s) {
  const ProcessId who = read_process(f["falsify"], s);
  if (who.role != Role::Agent) f["falsify"].fail("only an agent sends consensus samples");
  const std::vector<const char*> kinds = {"offset", "scale", "replay_from_s", "freeze"};
  if (std::count_if(kinds.begin(), kinds.end(), [&](const char* k) { return f[k].present(); }) != 1)
    f.fail("a falsify fault needs exactly one of offset, scale, replay_from_s or freeze");
  control::ConsensusAttackParams a;
  a.ibr_id = who.id;
  a.at_ns = w.at_ns;
  a.until_ns = w.until_ns;
  const bool plays_back = f["replay_from_s"].present() || f["freeze"].present();
  if (f["offset"].present()) {
    a.kind = control::AttackKind::offset;
    a.value = f["offset"].as_double();  // in the field's unit; any finite number
  }
  if (f["scale"].present()) {
    a.kind = control::AttackKind::scale;
    a.value = f["scale"].as_double();
  }
  if (f["replay_from_s"].present()) {
    a.kind = control::AttackKind::replay;
    a.replay_from_ns = f["replay_from_s"].as_duration_ns(kS);
    if (a.replay_from_ns >= w.at_ns)
      f["replay_from_s"].fail("must be before at_s (the replay plays a recording made earlier)");
  }
  if (f["freeze"].present()) {
    if (!f["freeze"].as_bool()) f["freeze"].fail("write freeze: true, or another kind of falsify");
    a.kind = control::AttackKind::freeze;
  }
  // Which value: one field, or (replay and freeze, the default there) the whole sample.
  const YamlField field = plays_back ? f["field"] : f.required("field");
  a.field = control::ConsensusField::all;
  if (field.present()) {
    const std::string name = field.as_string();
    const auto& names = control::consensus_field_names();
    const auto known = std::find_if(names.begin(), names.end(), [&](const auto& n) { return n.first == name; });
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n.first;
    if (known == names.end()) field.fail("'" + name + "' is not a consensus field (" + list + ")");
    if (known->second == control::ConsensusField::all && !plays_back)
      field.fail("'all' needs replay_from_s or freeze: an offset or a scale changes one field");
    a.field = known->second;
  }
  for (const control::ConsensusAttackParams& other : s.faults.attacks) {
    if (other.ibr_id == a.ibr_id && other.at_ns < a.until_ns && a.at_ns < other.until_ns)
      f["at_s"].fail("overlaps another falsify of agent" + std::to_string(a.ibr_id));
  }
  s.faults.attacks.push_back(a);
}

// One entry of `faults`: the key that names its kind, its target and window.
void read_fault(const YamlField& f, std::size_t index, Scenario& s, std::vector<ProcessFault>& processes) {
  f.allow_keys({"kill", "pause", "restart", "delay", "link", "cut", "short", "falsify", "at_s", "until_s", "delay_ms",
                "loss", "latency_ms", "wire", "field", "offset", "scale", "replay_from_s", "freeze"});
  const std::vector<const char*> kinds = {"kill", "pause", "restart", "delay", "link", "cut", "short", "falsify"};
  const auto named = std::count_if(kinds.begin(), kinds.end(), [&](const char* k) { return f[k].present(); });
  if (named != 1) f.fail("needs exactly one of kill, pause, restart, delay, link, cut, short or falsify");
  const ControlClock clock = s.clock();
  const auto tick = [&](SimTimeNs t) { return clock.first_tick_at_or_after(t); };
  const auto only = [&](std::initializer_list<const char*> unused) {
    for (const char* k : unused) {
      if (f[k].present()) f[k].fail("not used by this fault");
    }
  };
  if (f["falsify"].present()) {
    only({"delay_ms", "loss", "latency_ms", "wire"});
    read_attack(f, read_window(f, s, true), s);
    return;
  }
  only({"field", "offset", "scale", "replay_from_s", "freeze"});

  if (f["wire"].present() && !f["link"].present() && !f["cut"].present()) {
    f["wire"].fail("only a link or cut fault can be on the wire");
  }
  if (f["kill"].present() || f["restart"].present() || f["pause"].present()) {
    only({"delay_ms", "loss", "latency_ms"});
    const char* key = f["kill"].present() ? "kill" : f["restart"].present() ? "restart" : "pause";
    const ProcessFaultKind kind = f["kill"].present()      ? ProcessFaultKind::Kill
                                  : f["restart"].present() ? ProcessFaultKind::Restart
                                                           : ProcessFaultKind::Pause;
    const Window w = read_window(f, s, kind == ProcessFaultKind::Pause);
    const ProcessId who = read_process(f[key], s);
    if (kind == ProcessFaultKind::Restart && who.role != Role::Agent) f[key].fail("only agents can be restarted");
    processes.push_back({kind, who, tick(w.at_ns), kind == ProcessFaultKind::Pause ? tick(w.until_ns) : 0});
    return;
  }
  if (f["short"].present()) {
    only({"delay_ms", "loss", "latency_ms"});
    // Without until_s the short stays to the end of the run: only a breaker clears it.
    Window w = read_window(f, s, f["until_s"].present());
    if (!f["until_s"].present()) w.until_ns = s.time.duration_ns;
    read_short(f, w, index, s);
    return;
  }
  const Window w = read_window(f, s, true);
  const OutageWindow window{w.at_ns, w.until_ns};
  if (f["delay"].present()) {
    only({"loss", "latency_ms"});
    const ProcessId who = read_process(f["delay"], s);
    if (who.role != Role::Agent) f["delay"].fail("only an agent's outputs can be delayed");
    const std::int64_t d = f.required("delay_ms").as_duration_ns(kMs);
    LinkFaultConfig all_out;
    all_out.from_ibr = who.id;
    all_out.change = LinkChange{window, std::nullopt, std::nullopt, d};
    s.faults.links.push_back(all_out);
    s.faults.command_delays.push_back({who.id, window, d});
    return;
  }
  only({"delay_ms"});
  const bool cut = f["cut"].present();
  if (cut) only({"loss", "latency_ms"});
  if (f["wire"].present() && f["wire"].as_bool()) {
    read_wire_fault(f, window, s);
    return;
  }
  if (!cut && !f["loss"].present() && !f["latency_ms"].present()) f.fail("a link fault needs loss or latency_ms");
  LinkChange change{window, std::nullopt, std::nullopt, 0};
  if (f["loss"].present()) change.loss_probability = f["loss"].as_double_in(0.0, 1.0);
  if (f["latency_ms"].present()) change.latency_ns = f["latency_ms"].as_duration_ns(kMs);
  for (LinkFaultConfig c : read_links(f[cut ? "cut" : "link"], s)) {
    c.change = change;
    c.cut = cut;
    s.faults.links.push_back(c);
  }
}

}  // namespace

// "abg": the faulted phases, g for a fault to ground. At least one phase, each letter once;
// a single phase must go to ground (nothing else flows).
std::string parse_phases(const std::string& text, ShortCircuitConfig& c) {
  c.phases = {};
  c.grounded = false;
  for (char ch : text) {
    const std::size_t at = std::string("abc").find(ch);
    const bool repeat = at == std::string::npos ? (ch == 'g' && c.grounded) : c.phases[at];
    if ((at == std::string::npos && ch != 'g') || repeat)
      return "'" + text + "' must be phase letters a, b, c and g (to ground), each once, e.g. ag, bc, abg, abc";
    if (at == std::string::npos) c.grounded = true;
    else c.phases[at] = true;
  }
  const auto count = std::count(c.phases.begin(), c.phases.end(), true);
  if (count == 0) return "'" + text + "' names no phase";
  if (count == 1 && !c.grounded) return "'" + text + "': one phase alone carries no fault current; add g";
  return "";
}

void read_fault_points(const YamlField& points, Scenario& s) {
  points.for_each([&](const YamlField& p) {
    const std::string bus = lower_case(p.as_string());
    const auto& known = s.faults.fault_points;
    if (std::find(known.begin(), known.end(), bus) != known.end()) p.fail("bus " + bus + " is declared twice");
    s.faults.fault_points.push_back(bus);
  });
}

std::string phases_text(const ShortCircuitConfig& c) {
  std::string out;
  for (std::size_t p = 0; p < 3; ++p)
    if (c.phases[p]) out += "abc"[p];
  return c.grounded ? out + 'g' : out;
}

void read_faults(const YamlField& faults, Scenario& s) {
  std::vector<ProcessFault> processes;
  std::size_t index = 0;
  faults.for_each([&](const YamlField& f) { read_fault(f, index++, s, processes); });
  try {
    s.faults.processes = FaultSchedule(std::move(processes));
  } catch (const std::invalid_argument& e) {
    faults.fail(e.what());
  }
}

void read_policies(const YamlField& policies, Scenario& s) {
  policies.allow_keys({"lost_agent"});
  const std::string lost = policies["lost_agent"].as_string_or("hold_references");
  if (lost == "hold_references") s.policies.lost_agent = LostAgentPolicy::HoldReferences;
  else if (lost == "trip_breakers") s.policies.lost_agent = LostAgentPolicy::TripBreakers;
  else policies["lost_agent"].fail("must be hold_references or trip_breakers, not '" + lost + "'");
}

}  // namespace nmg
