#pragma once
// The time series of one run, by process, and the plant's closing records.
#include <cstdint>
#include <map>
#include <vector>

#include "nmg/results/closings.h"
#include "nmg/results/table.h"

namespace nmg::results {

struct RunTables {
  Table plant;
  std::map<std::uint16_t, Table> agents;  // by IBR id; no entry: the file is missing
  std::map<std::uint16_t, Table> relays;  // by breaker id
  std::vector<ClosingRecord> closings;    // closings.csv; empty if the plant wrote none

  const Table* agent(std::uint16_t ibr_id) const { return find(agents, ibr_id); }
  const Table* relay(std::uint16_t breaker_id) const { return find(relays, breaker_id); }

 private:
  static const Table* find(const std::map<std::uint16_t, Table>& m, std::uint16_t id) {
    const auto it = m.find(id);
    return it == m.end() ? nullptr : &it->second;
  }
};

}  // namespace nmg::results
