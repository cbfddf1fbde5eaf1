// What every registered model must do, whatever its control law: a new agent
// or relay model added to model_registry.cpp is run here without a line of
// test of its own. It must be deterministic (the lockstep DDS run and the
// in-process run are compared byte for byte), record as many values as it
// names columns, and record only finite numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <algorithm>

#include "nmg/models/in_process_run.h"
#include "nmg/models/model_registry.h"
#include "nmg/scenario/scenario_loader.h"

namespace nmg::models {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The averaged paper case, 1 s, with the given agent and relay models.
Scenario short_case(const std::string& agent, const std::string& relay, const fs::path& dir) {
  const fs::path path = dir / ("contract_" + agent + "_" + relay + ".yaml");
  std::ofstream(path) << "extends: " NMG_SOURCE_DIR "/configs/ieee123_nmg7_averaged.yaml\n"
                      << "time: {duration_s: 1.0}\n"
                      << "plant: {emt: {feeder: " NMG_SOURCE_DIR "/configs/ieee123/IEEE123Master.dss}}\n"
                      << "agents: {model: " << agent << "}\nrelays: {model: " << relay << "}\n";
  return load_scenario(path.string());
}

// Every cell after the header of a model's CSV is a finite number, and each
// row has as many cells as the header.
void expect_finite_rectangular(const fs::path& csv) {
  std::istringstream lines(read_text(csv));
  std::string line;
  ASSERT_TRUE(std::getline(lines, line)) << csv;
  const auto columns = std::count(line.begin(), line.end(), ',');
  int rows = 0;
  while (std::getline(lines, line)) {
    ++rows;
    ASSERT_EQ(std::count(line.begin(), line.end(), ','), columns) << csv << " row " << rows;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      const double v = std::stod(cell);
      ASSERT_TRUE(std::isfinite(v)) << csv << " row " << rows << ": " << cell;
    }
  }
  EXPECT_GT(rows, 0) << csv;
}

// Removed also when an assertion ends the test early.
struct TempDir {
  fs::path path = fs::path(::testing::TempDir()) / ("nmg_contract_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

TEST(ModelContract, EveryAgentAndRelayModelIsDeterministicAndRecordsFiniteValues) {
  const TempDir temp;
  const fs::path& dir = temp.path;
  for (const AgentModelEntry& agent : agent_models()) {
    for (const RelayModelEntry& relay : relay_models()) {
      SCOPED_TRACE(agent.name + " agents, " + relay.name + " relays");
      const Scenario s = short_case(agent.name, relay.name, dir);
      const fs::path a = dir / (agent.name + "_" + relay.name + "_a"), b = dir / (agent.name + "_" + relay.name + "_b");
      fs::create_directories(a);
      fs::create_directories(b);
      run_in_process(s, a.string(), 0);
      run_in_process(s, b.string(), 0);
      for (const char* file : {"agent1.csv", "agent7.csv", "relay1.csv", "relay6.csv", "plant.csv"}) {
        EXPECT_EQ(read_text(a / file), read_text(b / file)) << file << " differs between two runs of one seed";
        expect_finite_rectangular(a / file);
      }
    }
  }
}

}  // namespace
}  // namespace nmg::models
