#pragma once
// The model sections of a scenario (agents.paper, relays.paper, plant.emt) as
// typed structs, each read through one table of declarations (key, unit,
// range, meaning; the default is the struct's). docs/scenario.md's tables are
// these tables (`nmg params`); tests/models/parameter_docs_test.cpp keeps them
// equal.
#include <optional>
#include <string>
#include <vector>

#include "nmg/control/ibr_controller.h"
#include "nmg/control/overcurrent_50_51.h"
#include "nmg/control/relay_logic.h"
#include "nmg/emt_plant/emt_plant_config.hpp"
#include "nmg/scenario/parameter_table.h"
#include "nmg/scenario/scenario.h"

namespace nmg::models {

// Q_i* of eq. (7)'s b-term (paper_params.cpp).
enum class QRatioBase { connected_share, rated };

// Where an agent learns the islanded setpoints and ratings of the MGs of its cluster for the
// hand-over at connection (paper Sec. IV allows both): `consensus`, only from the consensus
// samples it receives (its communication neighbours); or `scenario`, every MG's values
// preloaded from the scenario ("determined by the operator at the tertiary level
// beforehand"), as a cluster can reach beyond one communication hop.
enum class SetpointSource { consensus, scenario };

// agents.paper: the per-IBR values (id, setpoints, rating) come from `ibrs`.
struct PaperAgentSection {
  control::IbrControllerParams controller;
  bool dapi_enabled = true;
  QRatioBase q_ratio_base = QRatioBase::connected_share;
  std::optional<control::Nanoseconds> consensus_max_age_ns;  // unset: 2.5 T_com
  SetpointSource setpoints_from = SetpointSource::consensus;
  bool plausibility_guard = false;  // refuse neighbours' implausible consensus samples (docs/attacks.md)
};

// The relays' overcurrent protection (docs/protection.md gives the reasons). Phase pickup:
// 1.5 x the rated current of one 1 MVA IBR at 4.16 kV (139 A): the 125-150 % of full load
// that phase-overcurrent practice sets (IEEE Std 242), with full load taken as what one
// MG's inverter can push through a tie. Definite time: 3 x 139 A, above what the inverters
// give a remote fault through a tie; 50 ms, three cycles, under the 100 ms a feeder fault
// lasts in the fault case.
control::OvercurrentParams default_relay_overcurrent();

struct PaperRelaySection {
  control::RelayLogicParams logic;
  control::OvercurrentParams overcurrent = default_relay_overcurrent();
};

const params::Table<PaperAgentSection>& paper_agent_parameters();
const params::Table<PaperRelaySection>& paper_relay_parameters();
const params::Table<emt_plant::EmtPlantConfig>& emt_plant_parameters();

// Q_i* of eq. (7) as `connected_share` reads it: the IBR's participation share
// of the islanded Q* of every MG, alpha_i sum_j Q*_j with alpha_i = S_i / sum_j S_j.
double connected_share_var(const Scenario& s, const IbrConfig& ibr);

// The sections as the scenario gives them (absent: every default). Errors are
// InputError naming the file and the field.
PaperAgentSection paper_agent_section(const Scenario& s);
PaperRelaySection paper_relay_section(const Scenario& s);

// The docs' rows of agents.paper, relays.paper or plant.emt.
std::vector<params::DocRow> model_doc_rows(const std::string& section);

}  // namespace nmg::models
