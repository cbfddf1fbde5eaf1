#pragma once
// Who talks to whom, derived once from the scenario, the same in every
// process: communication neighbours (consensus), physically adjacent IBRs
// (second-stage sync check, Fig. 3) and the IBRs on each breaker's two sides
// (relay inputs, Fig. 4).
#include <cstdint>
#include <vector>

#include "nmg/core/link_model.h"
#include "nmg/core/process_id.h"
#include "nmg/scenario/scenario.h"

namespace nmg {

struct Wiring {
  IdMask all_agents = 0;
  IdMask all_relays = 0;

  std::vector<std::uint16_t> comm_neighbours(std::uint16_t ibr) const;
  // IBRs of the same MG and of MGs one breaker away.
  std::vector<std::uint16_t> physical_neighbours(std::uint16_t ibr) const;
  // IBRs of the two MGs a breaker joins.
  std::vector<std::uint16_t> relay_inputs(std::uint16_t breaker) const;
  // Breakers whose relay reads this IBR's sync status.
  std::vector<std::uint16_t> relays_reading(std::uint16_t ibr) const;

  // DDS participant id of a process: launcher 0, plant 1, then the agents
  // and the relays in scenario order. Fixed ids avoid the id races of
  // simultaneous starts and keep the unicast discovery range exact.
  int participant_index(ProcessId p) const;
  int participant_count() const;
  // A replacement (restarted) process takes a participant id of its own,
  // participant_count() + slot (ReplacementSlots picks the slot): reusing its
  // predecessor's id would reuse its ports, and Fast DDS peers keep writing to
  // the dead process's shared-memory port. Throws std::out_of_range for a slot
  // outside [0, kReplacementIds).
  static constexpr int kReplacementIds = 8;
  int replacement_participant_index(int slot) const;
  // The participant ids unicast discovery probes: originals and replacements.
  int discovery_range() const { return participant_count() + kReplacementIds; }

  const Scenario* scenario = nullptr;
};

Wiring make_wiring(const Scenario& s);

// The link model of the scenario: defaults and per-link overrides.
LinkModel make_link_model(const Scenario& s);

}  // namespace nmg
