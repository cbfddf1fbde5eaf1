#include "nmg/models/model_parameters.h"

#include <numbers>

#include "nmg/control/units.h"
#include "nmg/network/regulators.hpp"

namespace nmg::models {

namespace {

using namespace params;
using control::Nanoseconds;

constexpr double kNsPerMs = 1.0e6;
constexpr double kNsPerS = 1.0e9;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

constexpr Conversion kHertzToRadPerS{[](double hz) { return kTwoPi * hz; },
                                     [](double rad_s) { return rad_s / kTwoPi; }};
constexpr Conversion kDegreesToRadians{[](double deg) { return control::degrees_to_radians(deg); },
                                       [](double rad) { return rad * 180.0 / std::numbers::pi; }};
constexpr Conversion kMicroseconds{[](double us) { return 1.0e-6 * us; }, [](double s) { return 1.0e6 * s; }};

// Ranges of the secondary control (docs/scenario.md): the integrator time
// constants positive; every weight non-negative, as a negative one turns eqs.
// (6)-(7) from restoring and averaging into diverging; the upper bounds a
// thousand times the defaults' order, far past where the scheme still
// synchronizes (docs/results.md), to catch unit slips (kV for V, ms for s).
constexpr double kMaxWeight = 1.0e3;

}  // namespace

control::OvercurrentParams default_relay_overcurrent() {
  control::OvercurrentParams p;
  p.pickup_a = 208.0;
  p.curve = control::InverseCurve::iec_standard_inverse;
  p.time_dial = 0.05;
  p.definite_pickup_a = 417.0;
  p.definite_delay_ns = 50 * 1'000'000;
  return p;
}

const Table<PaperAgentSection>& paper_agent_parameters() {
  using S = PaperAgentSection;
  static const Table<S> table{
      real<S>("droop.m_rad_s_per_w", [](auto& s) -> auto& { return s.controller.droop.m_rad_s_per_w; }, 0.0, 1.0,
              "rad/(s W)", "eq. (4) frequency droop m (Table II)"),
      real<S>("droop.n_v_per_var", [](auto& s) -> auto& { return s.controller.droop.n_v_per_var; }, 0.0, 1.0,
              "V/var", "eq. (5) voltage droop n, peak phase volts (Table II)"),
      real<S>("droop.f_star_hz", [](auto& s) -> auto& { return s.controller.droop.omega_star_rad_s; }, 1.0, 1000.0,
              "Hz", "nominal frequency f* (Table II); must be the plant's (60 Hz), `nmg validate` refuses another",
              kHertzToRadPerS),
      flag<S>("dapi.enabled", [](auto& s) -> auto& { return s.dapi_enabled; },
              "false sets eta = xi = a = b = 0: primary droop alone, no restoration, no Q consensus (Sec. IV)"),
      real<S>("dapi.k_s", [](auto& s) -> auto& { return s.controller.dapi.k_s; }, 1.0e-6, 1.0e6, "s",
              "eq. (6) integrator time constant k_i (BRIEF sec. 3, Simpson-Porco reproduction)"),
      real<S>("dapi.eta", [](auto& s) -> auto& { return s.controller.dapi.eta; }, 0.0, kMaxWeight, "-",
              "eq. (6) frequency restoration weight eta_i (BRIEF sec. 3)"),
      real<S>("dapi.kappa_s", [](auto& s) -> auto& { return s.controller.dapi.kappa_s; }, 1.0e-6, 1.0e6, "s",
              "eq. (7) integrator time constant kappa_i (BRIEF sec. 3, chosen: kappa = 1 takes 20 s)"),
      real<S>("dapi.xi", [](auto& s) -> auto& { return s.controller.dapi.xi; }, 0.0, kMaxWeight, "-",
              "eq. (7) voltage restoration weight xi_i (Table II)"),
      real<S>("dapi.a_gain", [](auto& s) -> auto& { return s.controller.dapi.a_gain; }, 0.0, kMaxWeight, "-",
              "scales a_ij in {0, 1} of eq. (6) (Table II)"),
      real<S>("dapi.b_gain_v", [](auto& s) -> auto& { return s.controller.dapi.b_gain_v; }, 0.0, kMaxWeight,
              "V per unit Q ratio", "scales b_ij in {0, 1} of eq. (7) (Table II, in SI)"),
      choice<S>("dapi.q_ratio_base", [](auto& s) -> auto& { return s.q_ratio_base; },
                std::vector<std::pair<std::string, QRatioBase>>{{"connected_share", QRatioBase::connected_share},
                                                                {"rated", QRatioBase::rated}},
                "Q_i* of eq. (7)'s b-term, r_i = Q_i/Q_i*: `connected_share` is the paper's, the IBR's "
                "participation share of the islanded Q* of every MG (alpha_i sum_j Q*_j; positive, or the scenario "
                "is refused); `rated` uses the IBR's rating, the earlier reading (docs/control.md)"),
      real<S>("phase_consensus.d_gain_per_s", [](auto& s) -> auto& { return s.controller.phase.d_gain_per_s; }, 0.0,
              kMaxWeight, "1/s", "scales d_ij in {0, 1} of eq. (8) (Table II, in SI)"),
      duration<S>("soft_start_s", [](auto& s) -> auto& { return s.controller.soft_start.ramp_ns; }, kNsPerS, 0.0, "s",
                  "V* ramps from 0 to nominal in this time (Sec. IV); 0 starts at nominal"),
      real<S>("v_star_v", [](auto& s) -> auto& { return s.controller.soft_start.v_nominal_v; }, 1.0, 1.0e6,
              "V, peak phase", "nominal voltage V* (Table II: 480 V line-to-line)"),
      real<S>("sync_check.max_frequency_error_hz",
              [](auto& s) -> auto& { return s.controller.sync_local.max_frequency_error_hz; }, 0.0, 10.0, "Hz",
              "Fig. 2 frequency condition (Table I)"),
      real<S>("sync_check.max_voltage_error_percent",
              [](auto& s) -> auto& { return s.controller.sync_local.max_voltage_error_fraction; }, 0.0, 100.0,
              "% of V*", "Fig. 2 voltage condition (Table I)", kPercentToFraction),
      real<S>("sync_check.max_phase_sum_deg", [](auto& s) -> auto& { return s.controller.sync_local.max_phase_sum_rad; },
              0.0, 360.0, "deg", "Fig. 2 phase condition (Table I)", kDegreesToRadians),
      duration<S>("sync_check.dwell_s", [](auto& s) -> auto& { return s.controller.sync_local.dwell_ns; }, kNsPerS, 0.0,
                  "s", "the conditions must hold this long before the flag rises (BRIEF; GridLAB-D holds 1.2 s)"),
      with_default_text(
          duration<S>("consensus_max_age_ms", [](auto& s) -> auto& { return s.consensus_max_age_ns.emplace(); },
                      kNsPerMs, 0.0, "ms",
                      "an older consensus sample is not used; 2.5 T_com tolerates one lost sample plus half a "
                      "period of latency (chosen, docs/control.md); must exceed T_com, or every sample is stale "
                      "before the next comes (`nmg validate` refuses it)"),
          "2.5 T_com (2500)"),
      duration<S>("sync_flag_max_age_ms", [](auto& s) -> auto& { return s.controller.sync_flag_max_age_ns; },
                  kNsPerMs, 0.0, "ms", "an older neighbour sync flag is not used (chosen, docs/control.md)"),
      flag<S>("tie_matching.enabled", [](auto& s) -> auto& { return s.controller.tie_matching.enabled; },
              "tie voltage matching, an addition to the paper (ANSI 25A's voltage matching): each IBR trims its V* "
              "until the voltages on the two sides of its MG's open breakers agree (docs/control.md); false is "
              "the paper's scheme as published"),
      real<S>("tie_matching.gain_per_s", [](auto& s) -> auto& { return s.controller.tie_matching.gain_per_s; }, 0.0,
              kMaxWeight, "1/s",
              "trim rate per unit of tie mismatch, each side half: a 0.2 s time constant between two one-IBR "
              "islands, faster than the 1 s dwell, slower than the voltage loop (chosen)"),
      real<S>("tie_matching.max_trim_percent",
              [](auto& s) -> auto& { return s.controller.tie_matching.max_trim_fraction; }, 0.0, 10.0, "% of V*",
              "largest trim per IBR: two sides cover 5 %, above the main job's worst tie (4.2 %); with Fig. 2's "
              "1 % a PCC stays within ANSI C84.1 range A, +-5 % (chosen)",
              kPercentToFraction),
      real<S>("tie_matching.release_s", [](auto& s) -> auto& { return s.controller.tie_matching.release_s; }, 0.0,
              1.0e3, "s", "once no open tie of the MG is live, the trim decays with this time constant (chosen)"),
      flag<S>("tie_matching.match_unbalance",
              [](auto& s) -> auto& { return s.controller.tie_matching.match_unbalance; },
              "with tie matching on, also match each side's unbalance V2/V1 through a negative-sequence reference "
              "of the inverter, so that every pole, not only the positive sequence, agrees across the breaker "
              "(docs/control.md)"),
      real<S>("tie_matching.max_unbalance_percent",
              [](auto& s) -> auto& { return s.controller.tie_matching.max_unbalance_trim; }, 0.0, 10.0, "% V2/V1",
              "largest negative-sequence reference per IBR: two sides cover 6 %, above the main job's worst tie "
              "(4.8 %); 3 % is ANSI C84.1 Annex D's supply unbalance limit (chosen)",
              kPercentToFraction),
      flag<S>("hand_over_setpoints", [](auto& s) -> auto& { return s.controller.hand_over_setpoints; },
              "participation factors at connection (Sec. IV); false keeps the islanded setpoints"),
      choice<S>("setpoints_from", [](auto& s) -> auto& { return s.setpoints_from; },
                std::vector<std::pair<std::string, SetpointSource>>{{"consensus", SetpointSource::consensus},
                                                                    {"scenario", SetpointSource::scenario}},
                "where the other MGs' islanded setpoints come from: `consensus` (every MG's entry relayed hop by "
                "hop in each Consensus sample: an MG k hops away is known after k T_com) or `scenario` (every MG, "
                "\"determined by the operator at the tertiary level beforehand\", Sec. IV)"),
      flag<S>("plausibility_guard.enabled", [](auto& s) -> auto& { return s.plausibility_guard; },
              "refuse a neighbour's consensus sample that no working IBR sends (an addition to the paper, against "
              "a compromised agent): a frequency past `plant.command_limits`, an Omega past that band plus twice the "
              "sender's droop m S_rated, |Q/Q*| past S_rated/Q*, |theta| past pi, |P*| or |Q*| past S_rated; the "
              "agent uses the sender's last plausible sample until it is stale (docs/attacks.md)"),
  };
  return table;
}

const Table<PaperRelaySection>& paper_relay_parameters() {
  using S = PaperRelaySection;
  static const Table<S> table{
      duration<S>("sync_max_age_ms", [](auto& s) -> auto& { return s.logic.sync_max_age_ns; }, kNsPerMs, 0.0, "ms",
                  "an older IBR_SYNC sample does not count for the Fig. 4 latch (chosen)"),
      real<S>("tie_voltage_check.max_difference_percent",
              [](auto& s) -> auto& { return s.logic.max_tie_voltage_difference; }, 0.0, 100.0, "% of V_nom",
              "the latch sets only while the two sides' voltages (|V1| for three poles) differ by at most this: "
              "twice Table I's 1 % (chosen; IEEE 1547 allows 3 % above 1.5 MVA); 0 turns the check off, the "
              "paper's scheme as published (docs/control.md)",
              kPercentToFraction),
      real<S>("overcurrent.pickup_a", [](auto& s) -> auto& { return s.overcurrent.pickup_a; }, 0.0, 1.0e6, "A, RMS",
              "51 element on the largest pole's one-cycle fundamental RMS: 1.5 x one 1 MVA IBR's rated current at "
              "4.16 kV (IEEE Std 242's 125-150 %; docs/protection.md); 0 turns it off"),
      choice<S>("overcurrent.curve", [](auto& s) -> auto& { return s.overcurrent.curve; },
                std::vector<std::pair<std::string, control::InverseCurve>>{
                    {"iec_standard_inverse", control::InverseCurve::iec_standard_inverse},
                    {"iec_very_inverse", control::InverseCurve::iec_very_inverse},
                    {"iec_extremely_inverse", control::InverseCurve::iec_extremely_inverse},
                    {"ieee_moderately_inverse", control::InverseCurve::ieee_moderately_inverse},
                    {"ieee_very_inverse", control::InverseCurve::ieee_very_inverse},
                    {"ieee_extremely_inverse", control::InverseCurve::ieee_extremely_inverse}},
                "the 51 element's curve (IEC 60255-151, IEEE C37.112)"),
      real<S>("overcurrent.time_dial", [](auto& s) -> auto& { return s.overcurrent.time_dial; }, 0.01, 100.0, "-",
              "TMS (IEC) or TD (IEEE) (docs/protection.md)"),
      {"overcurrent.definite_pickup_a", "A, RMS", "[0, " + number_text(1.0e6) + "]",
       "50/51DT element: 3 x 139 A, above what the inverters give a remote fault through a tie; 0 turns it off",
       [](const YamlField& f, S& s) {
         const double a = f.as_double_in(0.0, 1.0e6);
         s.overcurrent.definite_pickup_a = a > 0.0 ? std::optional<double>(a) : std::nullopt;
       },
       [](const S& s) { return number_text(s.overcurrent.definite_pickup_a.value_or(0.0)); }},
      duration<S>("overcurrent.definite_delay_ms", [](auto& s) -> auto& { return s.overcurrent.definite_delay_ns; },
                  kNsPerMs, 0.0, "ms",
                  "its delay: three cycles, under the 100 ms a feeder fault lasts in the fault case"),
  };
  return table;
}

const Table<emt_plant::EmtPlantConfig>& emt_plant_parameters() {
  using S = emt_plant::EmtPlantConfig;
  static const Table<S> table{
      with_default_text(
          text<S>("feeder", [](auto& s) -> auto& { return s.feeder_master_file; }, "a path",
                  "OpenDSS master file, relative to the scenario file"),
          "required"),
      choice<S>("bridge", [](auto& s) -> auto& { return s.bridge; },
                std::vector<std::pair<std::string, inverter::BridgeModel>>{
                    {"averaged", inverter::BridgeModel::averaged}, {"switching", inverter::BridgeModel::switching}},
                "`switching`: carrier PWM; use a 5 us `time.emt_step_us` (docs/inverter.md)"),
      {"regulator_taps", "", "`creg1a=7 creg2a=-1 ...`", "the regulators' tap steps (docs/feeder.md)",
       [](const YamlField& f, S& s) {
         try {
           s.regulator_taps = network::parse_tap_steps(f.as_string());
         } catch (const std::exception& e) {
           f.fail(e.what());
         }
       },
       [](const S&) { return std::string("the IEEE document's base-case taps"); }},
      real<S>("inverter.v_dc_v", [](auto& s) -> auto& { return s.inverter.v_dc_v; }, 1.0, 1.0e5, "V",
              "ideal DC link (docs/inverter.md)"),
      real<S>("inverter.carrier_hz", [](auto& s) -> auto& { return s.inverter.pwm.carrier_hz; }, 100.0, 1.0e6, "Hz",
              "PWM triangle carrier (docs/inverter.md)"),
      real<S>("inverter.pq_filter_rad_s", [](auto& s) -> auto& { return s.inverter.measurement.pq_filter_rad_s; }, 0.1,
              1.0e5, "rad/s", "P, Q low-pass corner (Pogaku et al. 2007)"),
      real<S>("inverter.current_limit_pu", [](auto& s) -> auto& { return s.inverter.control.current_limit_pu; }, 0.1,
              10.0, "pu", "inverter-side current reference saturation (docs/inverter.md)"),
      real<S>("inverter.control_sample_us", [](auto& s) -> auto& { return s.inverter.control.sample_period_s; }, 0.1,
              1.0e5, "us", "inner control sample period: twice per 10 kHz carrier period (docs/inverter.md)",
              kMicroseconds),
      choice<S>("inverter.pcc", [](auto& s) -> auto& { return s.inverter.pcc; },
                std::vector<std::pair<std::string, inverter::PccPoint>>{
                    {"filter_capacitor", inverter::PccPoint::filter_capacitor},
                    {"lv_terminal", inverter::PccPoint::lv_terminal}},
                "where V, theta, f, P and Q are measured (docs/inverter.md)"),
      real<S>("inverter.voltage_bandwidth_rad_s",
              [](auto& s) -> auto& { return s.inverter.control.voltage_bandwidth_rad_s; }, 1.0, 1.0e6, "rad/s",
              "k_pv / C_f (Pogaku et al. 2007)"),
      real<S>("inverter.voltage_integral_zero_rad_s",
              [](auto& s) -> auto& { return s.inverter.control.voltage_integral_zero_rad_s; }, 0.0, 1.0e6, "rad/s",
              "k_iv / k_pv (chosen: double pole at 500 rad/s)"),
      real<S>("inverter.current_bandwidth_rad_s",
              [](auto& s) -> auto& { return s.inverter.control.current_bandwidth_rad_s; }, 1.0, 1.0e6, "rad/s",
              "k_pc / L_f (Pogaku et al. 2007)"),
      real<S>("inverter.grid_current_feedforward",
              [](auto& s) -> auto& { return s.inverter.control.grid_current_feedforward; }, 0.0, 2.0, "-",
              "share of i_g fed forward (Pogaku et al. 2007)"),
      real<S>("inverter.unbalance_notch_hz", [](auto& s) -> auto& { return s.inverter.measurement.unbalance_notch_hz; },
              0.0, 1.0e4, "Hz", "notch on p, q, |v| and the PLL error at twice the fundamental; 0 turns it off"),
      real<S>("inverter.negative_sequence_gain",
              [](auto& s) -> auto& { return s.inverter.control.negative_sequence_gain; }, 0.0, 100.0, "-",
              "negative-sequence voltage regulation, x k_pv; 0 is off, the Pogaku structure (docs/inverter.md)"),
      real<S>("inverter.negative_sequence_quality",
              [](auto& s) -> auto& { return s.inverter.control.negative_sequence_quality; }, 0.1, 100.0, "-",
              "its band-pass quality factor (chosen: Q 2 went unstable at gain 4 in the joined NMG)"),
      real<S>("min_rcond", [](auto& s) -> auto& { return s.min_rcond; }, 0.0, 1.0, "-",
              "a factorization with a smaller KLU rcond estimate is an error (docs/emt.md)"),
      choice<S>("switching_damping", [](auto& s) -> auto& { return s.switching_damping; },
                std::vector<std::pair<std::string, emt::SwitchingDamping>>{
                    {"critical_damping_adjustment", emt::SwitchingDamping::critical_damping_adjustment},
                    {"none", emt::SwitchingDamping::none}},
                "the step across a breaker operation as two backward-Euler half steps (Marti & Lin 1989), or "
                "trapezoidal like every other step (docs/emt.md, \"Switching events\")"),
      integer<S>("waveforms.every_n_steps", [](auto& s) -> auto& { return s.waveforms.every_n_steps; }, 1, 1000000,
                 "record every n-th EMT step of `waveforms.nodes` to waveforms.csv (docs/outputs.md)"),
      duration<S>("waveforms.from_s", [](auto& s) -> auto& { return s.waveforms.from_ns; }, kNsPerS, 0.0, "s",
                  "start of the recorded window; at a 5 us step, 10 s of one bus is 2 million rows"),
      with_default_text(duration<S>("waveforms.to_s", [](auto& s) -> auto& { return s.waveforms.to_ns; }, kNsPerS,
                                    0.0, "s", "end of the recorded window"),
                        "the end"),
  };
  return table;
}

namespace {

}  // namespace

double connected_share_var(const Scenario& s, const IbrConfig& ibr) {
  double q_total_var = 0.0, s_total_va = 0.0;
  for (const IbrConfig& i : s.ibrs) {
    q_total_var += i.q_star_var.value_or(0.0);
    s_total_va += i.rating_va;
  }
  return ibr.rating_va / s_total_va * q_total_var;
}

PaperAgentSection paper_agent_section(const Scenario& s) {
  PaperAgentSection p;
  const YamlField f = s.agent_model.section("paper");
  read_section(f, paper_agent_parameters(), p);
  // Consensus comes every T_com: a limit at or below it makes every sample
  // stale before the next arrives, and the sums silently drop their neighbours.
  if (p.consensus_max_age_ns && *p.consensus_max_age_ns <= s.communication.t_com_ns) {
    f["consensus_max_age_ms"].fail("must exceed T_com (communication.t_com_ms = " +
                                   std::to_string(s.communication.t_com_ns / 1'000'000) + " ms), is " +
                                   std::to_string(*p.consensus_max_age_ns / 1'000'000) + " ms");
  }
  // Without DAPI (paper Sec. IV, last sentence) the secondary states stay 0:
  // primary droop alone, no frequency or voltage restoration, no Q consensus.
  if (!p.dapi_enabled) {
    control::DapiParams& d = p.controller.dapi;
    d.eta = d.xi = d.a_gain = d.b_gain_v = 0.0;
  }
  return p;
}

PaperRelaySection paper_relay_section(const Scenario& s) {
  PaperRelaySection p;
  read_section(s.relay_model.section("paper"), paper_relay_parameters(), p);
  return p;
}

std::vector<DocRow> model_doc_rows(const std::string& section) {
  if (section == "agents.paper") return doc_rows("agents.paper", paper_agent_parameters());
  if (section == "relays.paper") return doc_rows("relays.paper", paper_relay_parameters());
  if (section == "plant.emt") return doc_rows("plant.emt", emt_plant_parameters());
  return {};
}

}  // namespace nmg::models
