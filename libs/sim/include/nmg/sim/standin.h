#pragma once
// Stand-in dynamics that exercise every topic of the protocol before (and
// besides) the EMT plant and the paper's controllers: a linearized
// swing-free angle network, droop with a consensus-based frequency
// restoration, a phase pull, a sync flag and a latch. Not a physical model;
// kept for protocol tests and benchmarks.
#include <map>
#include <vector>

#include "nmg/scenario/scenario.h"
#include "nmg/sim/agent_model.h"
#include "nmg/sim/plant_model.h"
#include "nmg/sim/plant_nominal.h"
#include "nmg/sim/relay_model.h"

namespace nmg::sim {


class StandinPlant : public PlantModel {
 public:
  explicit StandinPlant(const Scenario& s);

  void set_breaker(std::uint16_t breaker_id, bool closed) override;
  void apply_command(const CommandData& command) override;
  void advance(SimTimeNs t_from, SimTimeNs t_to) override;
  MeasurementData measure(std::uint16_t ibr_id) const override;
  std::vector<std::string> record_columns() const override;
  void record_values(std::vector<double>& out) const override;
  // Angle (every pole alike) and slip from the two sides' IBRs, voltage difference from their
  // v_peak, P swing from p_of(); no currents (NaN). Windows end at a control period's end.
  bool measures_closings() const override { return true; }
  std::vector<ClosingMeasurement> take_closing_measurements(bool run_ending) override;

 private:
  struct Ibr {
    std::uint16_t id, mg;
    double load_w, theta_rad, omega_rad_s, v_peak_v;
    CommandData command;
  };
  struct Closing {
    ClosingMeasurement record;
    std::vector<double> p_at_close_w;  // per IBR
    bool running = true;
  };
  double p_of(const Ibr& i) const;
  const Ibr* ibr_in(std::uint16_t mg) const;
  Closing start_closing(const BreakerConfig& b) const;

  StandinConfig cfg_;
  std::vector<Ibr> ibrs_;
  std::vector<BreakerConfig> breakers_;
  std::map<std::uint16_t, bool> closed_;
  SimTimeNs t_ns_ = 0;  // end of the last advance
  std::vector<Closing> closings_;
};

class StandinAgent : public CopyableModel<StandinAgent, AgentModel> {
 public:
  StandinAgent(const Scenario& s, std::uint16_t ibr_id);
  AgentTickOutput step(const AgentTickInput& in) override;
  std::vector<std::string> record_columns() const override;
  void record_values(std::vector<double>& out) const override;

 private:
  StandinConfig cfg_;
  double dt_s_;
  double p_star_w_;
  double omega_secondary_ = 0.0;
  double omega_cmd_ = kNominalOmega;
  bool sync_local_ = false, sync_ = false;
};

class StandinRelay : public CopyableModel<StandinRelay, RelayModel> {
 public:
  bool step(const RelayTickInput& in) override;
  std::vector<std::string> record_columns() const override { return {"close"}; }
  void record_values(std::vector<double>& out) const override { out.push_back(closed_ ? 1.0 : 0.0); }

 private:
  bool closed_ = false;
};

}  // namespace nmg::sim
