#pragma once
// The scenario: one YAML file describes a whole run (docs/scenario.md lists
// every field with its unit and default). Times are kept as integer ns.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "nmg/core/fault_schedule.h"
#include "nmg/core/link_model.h"
#include "nmg/core/sim_time.h"
#include "nmg/control/consensus_attack.h"
#include "nmg/control/paper_parameters.h"
#include "nmg/feeder/nmg_layout.hpp"
#include "nmg/scenario/yaml_field.h"

namespace nmg {

enum class ClockMode { Lockstep, Realtime };
// A model chosen by name (`plant.model`, `agents.model`, `relays.model`) from
// the models library's registry (libs/models/model_registry.cpp,
// docs/extending.md). The map's other keys, apart from those the scenario reads
// itself (`own_keys`), are models' own sections, e.g. `agents.paper`: they travel
// here unread until that model parses them through its declarations.
struct ModelChoice {
  std::string name = "standin";  // every kind has a stand-in (libs/sim/standin.h)
  YamlField name_field = YamlField::absent("", "model");  // for errors: the `model` field
  YamlField map = YamlField::absent("", "");              // the whole `agents` map, for errors
  std::vector<std::string> own_keys;                      // read by the scenario itself
  std::map<std::string, YamlField> sections;              // by model name
  // The model's own section; absent when the scenario has none.
  YamlField section(const std::string& model) const;
};

struct TimeConfig {
  ClockMode mode = ClockMode::Lockstep;
  std::int64_t control_period_ns = control::paper::kControlPeriodNs;
  std::int64_t emt_step_ns = 20'000;            // must divide the control period
  std::int64_t duration_ns = 10 * kNsPerSecond;
  double realtime_scale = 1.0;                  // realtime mode: sim seconds per wall second
};

struct DirectedLinkConfig {
  std::uint16_t from_ibr = 0;
  std::uint16_t to_ibr = 0;   // 0 with to_relay set: a link to a relay
  std::uint16_t to_relay = 0;
  LinkParams params;
};

struct CommunicationConfig {
  std::int64_t t_com_ns = kNsPerSecond;  // paper: T_com = 1 s
  std::vector<std::pair<std::uint16_t, std::uint16_t>> edges;  // undirected IBR pairs
  LinkParams default_agent_link;  // agent -> agent
  LinkParams default_relay_link;  // agent -> relay
  std::vector<DirectedLinkConfig> links;
};

struct DdsConfig {
  std::optional<int> domain_id;          // unset: the launcher picks a free one per run
  std::string transport = "shm+udp";     // shm+udp | udp
  // Off by default: a killed reader never releases its data-sharing slots,
  // and the writer then blocks on every write (measured: a killed agent
  // stalled the plant and its heartbeats); it was no faster here either.
  bool data_sharing = false;
  std::int64_t lease_ns = 4 * kNsPerSecond;
  std::int64_t heartbeat_ns = 250 * kNsPerMilli;
  // Discovery's own participant lease: long, so that a starved announcement
  // never unmatches healthy endpoints; deaths are caught by the heartbeats.
  std::int64_t participant_lease_ns = 10 * kNsPerSecond;
  std::int64_t stall_timeout_ns = 20 * kNsPerSecond;
  std::int64_t startup_timeout_ns = 60 * kNsPerSecond;
  std::string profiles_xml;              // optional Fast DDS XML profiles file
};

// Where a DDS run's processes live (docs/deployment.md): all on this host,
// or each in a network namespace of its own ("test host"), talking UDPv4
// over a bridge with the addresses the launcher assigns.
enum class HostsMode { Single, Netns };
struct HostsConfig {
  HostsMode mode = HostsMode::Single;
  // The run on domain d takes the subnet <prefix16>.d.0/24.
  std::string prefix16 = "10.213";
};

// DDS-Security (docs/security.md): the launcher makes a fresh CA, one
// identity and one permissions document per process, and a governance
// document at the start of each secure run.
struct SecurityConfig {
  bool enabled = false;
  // Certificates and permissions are made per run and valid for this many
  // days (the permissions from an hour before the start: host clocks differ).
  int validity_days = 7;
};

struct MicrogridConfig {
  std::uint16_t id = 0;
  std::string name;
};

struct IbrConfig {
  std::uint16_t id = 0;
  std::string name;
  std::uint16_t mg = 0;
  std::string bus;
  double rating_va = 1.0e6;
  // Islanded setpoints P_i*, Q_i* (paper Sec. IV: the MG's served load).
  // Unset: the paper agent takes its MG's nominal load from the feeder.
  std::optional<double> p_star_w;
  std::optional<double> q_star_var;
};

struct BreakerConfig {
  std::uint16_t id = 0;
  std::string name;
  std::uint16_t mg_a = 0;
  std::uint16_t mg_b = 0;
  bool initially_closed = false;
};

// Scheduled faults (docs/faults.md). Process faults (kill, pause, restart)
// are in control ticks; the link and command faults in simulated time.
struct LinkFaultConfig {
  std::uint16_t from_ibr = 0;
  std::optional<ProcessId> to;  // an agent or a relay; unset: every link out of from_ibr
  LinkChange change;            // its window, and the latency or loss in force inside it
  bool cut = false;             // nothing sent inside the window gets through
};

// Loss or a cut on the wire between test hosts (docs/deployment.md): nftables
// in the host of `from` drops its packets, to the host of `to` only when set
// (else every packet in or out), inside the window. Not in the link model.
struct WireFaultConfig {
  ProcessId from;
  std::optional<ProcessId> to;
  OutageWindow window;
  double loss = 1.0;  // a cut drops everything
};

// An agent's commands reach the plant delay_ns late when sent inside the window.
struct CommandDelayConfig {
  std::uint16_t ibr_id = 0;
  OutageWindow window;
  std::int64_t delay_ns = 0;
};

// An electrical short at a feeder bus (docs/faults.md, "Electrical faults"):
// each faulted phase through r_ohm to a fault point, and the fault point
// through r_ground_ohm to ground if grounded. The EMT plant closes it at the
// window's start and opens it at its end, to the EMT step.
struct ShortCircuitConfig {
  std::size_t fault_index = 0;  // its entry in `faults`, for messages
  std::string bus;              // as the feeder names it, lower case
  std::array<bool, 3> phases{};  // a, b, c
  bool grounded = false;
  double r_ohm = 0.0;
  double r_ground_ohm = 0.0;
  OutageWindow window;
};

// The phases as the scenario writes them: "ag", "bc", "abcg".
std::string phases_text(const ShortCircuitConfig& c);
// Reads such a text into c.phases and c.grounded: a, b, c and g (to ground), each once, at
// least one phase, a single phase only with g. Returns the problem, or "" when it reads.
std::string parse_phases(const std::string& text, ShortCircuitConfig& c);

struct FaultsConfig {
  FaultSchedule processes;
  std::vector<LinkFaultConfig> links;
  std::vector<WireFaultConfig> wire;
  std::vector<CommandDelayConfig> command_delays;
  std::vector<ShortCircuitConfig> shorts;
  // Staged attacks on consensus samples (`falsify`, docs/attacks.md): at most one at a time per agent.
  std::vector<control::ConsensusAttackParams> attacks;
  // Buses that can take an on-demand short (`fault_points`, lower case): their fault paths
  // are in the plant's matrix from the start (docs/faults.md, "On demand").
  std::vector<std::string> fault_points;
};

// What the plant does with the inverter of an agent that left the run:
// hold its last references (it keeps forming its grid), or also open every
// breaker of its microgrid and keep them open.
enum class LostAgentPolicy { HoldReferences, TripBreakers };

struct PolicyConfig {
  LostAgentPolicy lost_agent = LostAgentPolicy::HoldReferences;
};

// Stand-in dynamics drive the protocol until the EMT plant and the paper's
// controllers take over; they are kept for protocol tests and benchmarks.
struct StandinConfig {
  double coupling_w_per_rad = 2.0e5;   // active power per rad of angle across a closed breaker
  double load_w_base = 3.0e5;          // IBR i serves load_w_base * (1 + 0.1 i)
  double droop_rad_s_per_w = 1.0e-6;   // paper Table II m
  double consensus_gain = 0.5;         // per second
  double sync_tolerance_rad_s = 0.02 * 2.0 * 3.141592653589793;
};

// Commands the plant refuses as not physical (plant.command_limits): the
// inverters' references must stay within these bands around the plant's
// nominal 60 Hz and V* (480 V line-to-line, peak phase). Chosen generously,
// well past any operating point the scheme reaches (IEEE 1547's trip limits
// are 56.5-62 Hz and 1.2 pu) and past the soft start's ramp from 0 V, so
// they only catch what cannot come from a working controller.
struct CommandLimits {
  double max_frequency_deviation_pct = 5.0;  // |omega_ref / omega_nominal - 1|
  double max_voltage_pu = 1.5;               // |v_ref| / V* (eq. 5 may go a few volts below 0 at t = 0)
  double max_unbalance_fraction = 0.10;      // |V2/V1| of the unbalance reference (matching uses <= 0.03)
};

struct Scenario {
  std::string source_file;
  std::string name;
  std::uint64_t seed = 1;
  TimeConfig time;
  CommunicationConfig communication;
  DdsConfig dds;
  SecurityConfig security;
  HostsConfig hosts;
  // The NMG layout file (`layout`, docs/feeder.md): with one, the microgrids, the IBRs' buses
  // and ratings, the breakers and the communication graph below are derived from it.
  std::optional<feeder::NmgLayout> layout;
  std::vector<MicrogridConfig> microgrids;
  std::vector<IbrConfig> ibrs;
  std::vector<BreakerConfig> breakers;
  ModelChoice plant_model;
  ModelChoice agent_model;
  ModelChoice relay_model;
  StandinConfig standin;
  CommandLimits command_limits;
  int record_decimation = 1;  // record every n-th control tick
  // fig6.csv's most rows: a longer run is drawn as its min/max envelope (libs/results/fig6_data.h).
  int plot_max_rows = 4000;
  FaultsConfig faults;
  PolicyConfig policies;

  ControlClock clock() const { return ControlClock{time.control_period_ns}; }
  // Ids in scenario order.
  std::vector<std::uint16_t> ibr_ids() const;
  std::vector<std::uint16_t> breaker_ids() const;
  Tick last_tick() const { return time.duration_ns / time.control_period_ns; }
};

}  // namespace nmg
