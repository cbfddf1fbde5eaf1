#include "nmg/results/run_folder.h"

#include <filesystem>
#include <fstream>

#include "nmg/core/input_error.h"
#include "nmg/core/input_file.h"
#include "nmg/results/csv_table.h"
#include "nmg/recording/output_files.h"

namespace nmg::results {

std::string read_text_file(const std::string& path) { return read_input_file(path, "file"); }

Table read_csv_table(const std::string& path) {
  check_input_file(path, "file");
  std::ifstream in(path);
  if (!in) throw InputError(path, "file", "cannot be opened");
  return parse_csv_table(in, path);
}

RunTables load_run_tables(const std::string& dir, const Scenario& s) {
  RunTables t;
  const std::string plant = recording::timeseries_path(dir, {Role::Plant, 0});
  if (!std::filesystem::exists(plant)) throw InputError(plant, "file", "missing: not the folder of a run");
  t.plant = read_csv_table(plant);
  const auto load_if_present = [&](std::map<std::uint16_t, Table>& into, Role role, std::uint16_t id) {
    const std::string path = recording::timeseries_path(dir, {role, id});
    if (std::filesystem::exists(path)) into.emplace(id, read_csv_table(path));
  };
  for (const IbrConfig& i : s.ibrs) load_if_present(t.agents, Role::Agent, i.id);
  for (const BreakerConfig& b : s.breakers) load_if_present(t.relays, Role::Relay, b.id);
  const std::string closings = dir + "/" + kClosingsFile;
  if (std::filesystem::exists(closings)) t.closings = parse_closings(read_text_file(closings), closings);
  return t;
}

}  // namespace nmg::results
