// The IEEE documents' VOLTAGE PROFILE tables (tests/data/ieee*_published_voltages.csv: one row per
// node, `node,Va_pu,Va_deg,Vb_pu,Vb_deg,Vc_pu,Vc_deg,mi_to_SR,basis`) and their comparison with a
// power-flow result, node-phase by node-phase.
#pragma once

#include "nmg/powerflow/powerflow.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace nmg::powerflow::testing {

struct PublishedValue {
  std::string node;  // as printed
  int phase = 0;     // 1, 2, 3 = column a, b, c (line-to-line tables: ab, bc, ca)
  double v_pu = 0.0, angle_deg = 0.0;
};

// The data rows of a table file: comment lines (#) and the header row left out.
std::vector<std::string> published_data_lines(const std::filesystem::path& csv);

// Every printed value; empty cells are absent.
std::vector<PublishedValue> read_published_profile(const std::filesystem::path& csv);

struct NodeDifference {
  std::string node;  // as printed
  int phase = 0;
  double v_pu = 0.0, angle_deg = 0.0;  // solved - published
};

struct Difference {
  double v_pu = 0.0, angle_deg = 0.0;  // worst absolute differences
  std::string v_at, angle_at;          // node.phase where they are
  int compared = 0;
  std::vector<NodeDifference> each;
};

// Compares every published value whose node maps to a bus (`bus_of`: printed node -> OpenDSS
// bus; nodes absent from the map are the bus of the same name, nodes mapped to "" skipped).
// `line_to_line`: the table holds V_ab, V_bc, V_ca. Angles are taken relative to
// `angle_reference_deg` added to the published ones (the table's reference is not the solver's).
Difference compare_profile(const PowerFlowResult& r, const std::vector<PublishedValue>& published,
                           const std::map<std::string, std::string>& bus_of, bool line_to_line,
                           double angle_reference_deg);

}  // namespace nmg::powerflow::testing
