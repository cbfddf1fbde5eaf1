#include "nmg/results/merged_timeseries.h"

#include "nmg/results/number_text.h"

namespace nmg::results {

namespace {

struct Joined {
  const Table* table;
  std::string prefix;
};

std::vector<Joined> joined_tables(const RunTables& t, const Scenario& s) {
  std::vector<Joined> out;
  for (const IbrConfig& i : s.ibrs) {
    if (const Table* a = t.agent(i.id)) out.push_back({a, "agent" + std::to_string(i.id) + "_"});
  }
  for (const BreakerConfig& b : s.breakers) {
    if (const Table* r = t.relay(b.id)) out.push_back({r, "relay" + std::to_string(b.id) + "_"});
  }
  return out;
}

void write_header(std::ostream& out, const Table& plant, const std::vector<Joined>& joined) {
  std::string line = "tick,time_s";
  for (std::size_t c = 2; c < plant.columns().size(); ++c) line += "," + plant.columns()[c];
  for (const Joined& j : joined) {
    for (std::size_t c = 2; c < j.table->columns().size(); ++c) line += "," + j.prefix + j.table->columns()[c];
  }
  out << line << '\n';
}

// The values of row r from column `from` on, each preceded by a comma.
void append_values(std::string& line, const Table& t, std::size_t r, std::size_t from) {
  for (std::size_t c = from; c < t.columns().size(); ++c) line += "," + round_trip_number(t.at(r, c));
}

void write_row(std::ostream& out, const Table& plant, std::size_t r, const std::vector<Joined>& joined) {
  std::string line = std::to_string(plant.tick(r)) + "," + time_text(plant.time_s(r));
  append_values(line, plant, r, 2);
  for (const Joined& j : joined) {
    if (const auto jr = j.table->row_of_tick(plant.tick(r))) {
      append_values(line, *j.table, *jr, 2);
    } else if (j.table->columns().size() > 2) {
      line.append(j.table->columns().size() - 2, ',');
    }
  }
  out << line << '\n';
}

}  // namespace

void write_merged_timeseries(std::ostream& out, const RunTables& t, const Scenario& s) {
  const std::vector<Joined> joined = joined_tables(t, s);
  write_header(out, t.plant, joined);
  for (std::size_t r = 0; r < t.plant.row_count(); ++r) write_row(out, t.plant, r, joined);
}

}  // namespace nmg::results
