// export-network: the assembled circuit as JSON (format "nmg-network", docs/network_json.md),
// complete enough for any circuit solver to rebuild the same circuit, and read back.
#pragma once

#include <filesystem>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "nmg/feeder/circuit_description.hpp"

namespace nmg::feeder {

inline constexpr int kNetworkJsonVersion = 1;

// A document that is not valid nmg-network JSON; what() names the JSON path, e.g.
// "network JSON /lines/4/r_ohm: expected a 3 x 3 matrix of numbers".
class NetworkJsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void write_network_json(const CircuitDescription& circuit, std::ostream& out);
// Throws std::runtime_error if the file cannot be written.
void write_network_json(const CircuitDescription& circuit, const std::filesystem::path& file);

CircuitDescription read_network_json(std::istream& in);
// Throws std::runtime_error if the file cannot be read, NetworkJsonError if it is not valid.
CircuitDescription read_network_json(const std::filesystem::path& file);

}  // namespace nmg::feeder
