#include "nmg/scenario/scenario_parameters.h"

#include <cstdio>

namespace nmg {

namespace {

constexpr double kUs = 1.0e3;
constexpr double kMs = 1.0e6;
constexpr double kS = 1.0e9;

using namespace params;

}  // namespace

const Table<TimeConfig>& time_parameters() {
  static const Table<TimeConfig> table{
      choice<TimeConfig>("mode", [](auto& t) -> auto& { return t.mode; },
                         std::vector<std::pair<std::string, ClockMode>>{{"lockstep", ClockMode::Lockstep},
                                                                       {"realtime", ClockMode::Realtime}},
                         "lockstep is reproducible bit for bit (docs/protocol.md)"),
      duration<TimeConfig>("control_period_ms", [](auto& t) -> auto& { return t.control_period_ns; }, kMs, 1.0e-3, "ms",
                           "paper Sec. IV: primary and secondary control step"),
      duration<TimeConfig>("emt_step_us", [](auto& t) -> auto& { return t.emt_step_ns; }, kUs, 1.0e-3, "us",
                           "averaged-inverter EMT step (brief section 3); must divide the control period exactly, "
                           "else an error"),
      duration<TimeConfig>("duration_s", [](auto& t) -> auto& { return t.duration_ns; }, kS, 0.0, "s",
                           "paper Fig. 6 horizon; the run has floor(duration / control period) ticks"),
      real<TimeConfig>("realtime_scale", [](auto& t) -> auto& { return t.realtime_scale; }, 1.0e-3, 1.0e3,
                       "sim s per wall s", "realtime mode only"),
  };
  return table;
}

const Table<CommunicationConfig>& communication_parameters() {
  static const Table<CommunicationConfig> table{
      duration<CommunicationConfig>("t_com_ms", [](auto& c) -> auto& { return c.t_com_ns; }, kMs, 1.0e-3, "ms",
                                    "consensus publish period T_com (paper Table II)"),
  };
  return table;
}

const Table<DdsConfig>& dds_parameters() {
  static const Table<DdsConfig> table{
      {"domain_id", "", "[0, 232] or `auto`", "auto: the launcher locks a free id per run",
       [](const YamlField& f, DdsConfig& d) {
         if (f.as_string() != "auto") d.domain_id = static_cast<int>(f.as_int_in(0, 232));
       },
       [](const DdsConfig& d) { return d.domain_id ? std::to_string(*d.domain_id) : std::string("auto"); }},
      choice<DdsConfig>("transport", [](auto& d) -> auto& { return d.transport; },
                        std::vector<std::pair<std::string, std::string>>{{"shm+udp", "shm+udp"}, {"udp", "udp"}},
                        "UDP is on loopback only; the launcher always talks over it (it keeps no shared memory of "
                        "its own, so even a killed launcher leaves none behind)"),
      flag<DdsConfig>("data_sharing", [](auto& d) -> auto& { return d.data_sharing; },
                      "Fast DDS data-sharing for the per-tick topics. Off: a killed reader never releases its "
                      "data-sharing slots and the writer then blocks on every write (seen: a killed agent stalled "
                      "the plant long enough for every lease to expire); measured no faster here (2.09 ms median "
                      "with it off vs 2.1-2.6 ms on)"),
      duration<DdsConfig>("lease_ms", [](auto& d) -> auto& { return d.lease_ns; }, kMs, 10.0, "ms",
                          "liveliness lease; 4 s tolerates a loaded 2-core CI machine with two 15-process runs at "
                          "once, where a process joining mid-run (a scheduled restart) was measured to hold up "
                          "every heartbeat for about 2 s, while still dropping a hung process well before the "
                          "stall timeout (a killed one the launcher sees at once)"),
      duration<DdsConfig>("heartbeat_ms", [](auto& d) -> auto& { return d.heartbeat_ns; }, kMs, 1.0, "ms",
                          "heartbeat period, at most half the lease"),
      duration<DdsConfig>("participant_lease_ms", [](auto& d) -> auto& { return d.participant_lease_ns; }, kMs, 100.0,
                          "ms",
                          "DDS discovery's participant lease: long, so that starved announcements on a loaded "
                          "machine never unmatch healthy endpoints; deaths are detected by the heartbeats and the "
                          "launcher"),
      duration<DdsConfig>("stall_timeout_ms", [](auto& d) -> auto& { return d.stall_timeout_ns; }, kMs, 10.0, "ms",
                          "a tick nobody finishes in this time drops whom the stall is blamed on: a silent process, or "
                          "the sender of a sample lost on the way, not its waiting receivers (docs/protocol.md)"),
      duration<DdsConfig>("startup_timeout_ms", [](auto& d) -> auto& { return d.startup_timeout_ns; }, kMs, 10.0, "ms",
                          "discovery and matching of all processes"),
      text<DdsConfig>("profiles_xml", [](auto& d) -> auto& { return d.profiles_xml; }, "a path",
                      "Fast DDS XML profiles (relative to the working folder; must exist); its `nmg_participant` "
                      "profile replaces the transports above"),
  };
  return table;
}

const Table<SecurityConfig>& security_parameters() {
  static const Table<SecurityConfig> table{
      flag<SecurityConfig>("enabled", [](auto& c) -> auto& { return c.enabled; },
                           "DDS-Security: authenticated, access-controlled, encrypted run (docs/security.md); "
                           "`nmg run --secure` sets it too"),
      integer<SecurityConfig>("validity_days", [](auto& c) -> auto& { return c.validity_days; }, 1, 3650,
                              "how long the run's certificates and permissions stay valid (they are made afresh "
                              "per run, so a week covers any run; the permissions from an hour before the start, for "
                              "clock differences between hosts)"),
  };
  return table;
}

const Table<HostsConfig>& hosts_parameters() {
  static const Table<HostsConfig> table{
      choice<HostsConfig>("mode", [](auto& c) -> auto& { return c.mode; },
                          std::vector<std::pair<std::string, HostsMode>>{{"single", HostsMode::Single},
                                                                         {"netns", HostsMode::Netns}},
                          "single: every process on this host (shared memory and loopback); netns: each in a network "
                          "namespace of its own, UDPv4 only over a bridge, as on separate machines; needs root "
                          "(CAP_NET_ADMIN and CAP_SYS_ADMIN, docs/deployment.md); `nmg run --hosts netns` sets it too"),
      {"prefix16", "", "two octets `a.b`", "netns: the run on DDS domain d takes the subnet a.b.d.0/24 (host n of the "
       "launch plan at .n+2, the bridge and launcher at .1), so runs on other domains never collide; pick one no "
       "network of the machine uses",
       [](const YamlField& f, HostsConfig& c) {
         const std::string v = f.as_string();
         int a = -1, b = -1;
         char rest = 0;
         if (std::sscanf(v.c_str(), "%d.%d%c", &a, &b, &rest) != 2 || a < 0 || a > 255 || b < 0 || b > 255) {
           f.fail("must be two octets like 10.213, not '" + v + "'");
         }
         c.prefix16 = std::to_string(a) + "." + std::to_string(b);
       },
       [](const HostsConfig& c) { return c.prefix16; }},
  };
  return table;
}

const Table<StandinConfig>& standin_parameters() {
  // Stand-in values are chosen only to exercise every topic (breakers close
  // after a few seconds); they are not physics.
  static const Table<StandinConfig> table{
      real<StandinConfig>("coupling_w_per_rad", [](auto& c) -> auto& { return c.coupling_w_per_rad; }, 0.0, 1.0e12,
                          "W/rad", "active power per rad of angle across a closed breaker (chosen)"),
      real<StandinConfig>("load_w_base", [](auto& c) -> auto& { return c.load_w_base; }, 0.0, 1.0e12, "W",
                          "IBR i serves load_w_base (1 + 0.1 i) (chosen)"),
      real<StandinConfig>("droop_rad_s_per_w", [](auto& c) -> auto& { return c.droop_rad_s_per_w; }, 0.0, 1.0,
                          "rad/(s W)", "frequency droop, the paper's m (Table II)"),
      real<StandinConfig>("consensus_gain", [](auto& c) -> auto& { return c.consensus_gain; }, 0.0, 1.0e3, "1/s",
                          "frequency consensus gain (chosen)"),
      real<StandinConfig>("sync_tolerance_hz", [](auto& c) -> auto& { return c.sync_tolerance_rad_s; }, 0.0, 10.0,
                          "Hz", "frequency difference under which a breaker may close (chosen)",
                          Conversion{[](double hz) { return 2.0 * 3.141592653589793 * hz; },
                                     [](double rad_s) { return rad_s / (2.0 * 3.141592653589793); }}),
  };
  return table;
}

const Table<CommandLimits>& command_limit_parameters() {
  static const Table<CommandLimits> table{
      real<CommandLimits>("max_frequency_deviation_pct", [](auto& c) -> auto& { return c.max_frequency_deviation_pct; },
                          0.01, 50.0, "%",
                          "a command whose omega_ref is further than this from 60 Hz is refused (`command_refused`) "
                          "and never integrated; past IEEE 1547's trip limits (56.5-62 Hz), so it catches only what "
                          "no working controller sends (issue 20's forged omega = 400 rad/s is 6.1 % off)"),
      real<CommandLimits>("max_voltage_pu", [](auto& c) -> auto& { return c.max_voltage_pu; }, 1.0, 10.0, "pu of V*",
                          "a command whose |v_ref| exceeds this times V*, or that is not finite, is refused; past "
                          "IEEE 1547's 1.2 pu and the soft start's ramp"),
      real<CommandLimits>("max_unbalance_percent", [](auto& c) -> auto& { return c.max_unbalance_fraction; }, 0.1,
                          100.0, "% V2/V1",
                          "a command whose negative-sequence reference |V2/V1| exceeds this, or is not finite, is "
                          "refused; over three times the tie unbalance matching's own 3 % limit",
                          kPercentToFraction),
  };
  return table;
}

const Table<Scenario>& output_parameters() {
  static const Table<Scenario> table{
      integer<Scenario>("decimation", [](auto& s) -> auto& { return s.record_decimation; }, 1, 1000000,
                        "record every n-th control tick"),
      integer<Scenario>("plot_max_rows", [](auto& s) -> auto& { return s.plot_max_rows; }, 100, 100000000,
                        "most rows of fig6.csv, the data fig6.gp draws: a run with more recorded ticks is drawn as "
                        "its min/max envelope over this many / 2 buckets. 4000: 2000 buckets over the plot's "
                        "1250-pixel-wide axes, under a pixel each, so the envelope is the full line's picture and "
                        "gnuplot reads a 1 MB file however long the run"),
  };
  return table;
}

std::vector<DocRow> scenario_doc_rows(const std::string& section) {
  if (section == "time") return doc_rows("time", time_parameters());
  if (section == "communication") return doc_rows("communication", communication_parameters());
  if (section == "dds") return doc_rows("dds", dds_parameters());
  if (section == "security") return doc_rows("security", security_parameters());
  if (section == "hosts") return doc_rows("hosts", hosts_parameters());
  if (section == "plant.standin") return doc_rows("plant.standin", standin_parameters());
  if (section == "plant.command_limits") return doc_rows("plant.command_limits", command_limit_parameters());
  if (section == "output") return doc_rows("output", output_parameters());
  return {};
}

}  // namespace nmg
