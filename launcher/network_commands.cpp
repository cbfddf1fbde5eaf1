#include "network_commands.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "nmg/core/input_error.h"
#include "nmg/feeder/describe_network.hpp"
#include "nmg/feeder/layout_check.hpp"
#include "nmg/feeder/network_json.hpp"
#include "nmg/feeder/nmg_network.hpp"
#include "nmg/network/dss_error.hpp"
#include "nmg/network/opendss_reader.hpp"
#include "nmg/network/regulators.hpp"
#include "nmg/powerflow/fault_csv.hpp"
#include "nmg/powerflow/powerflow.hpp"
#include "nmg/powerflow/short_circuit.hpp"
#include "nmg/powerflow/voltage_csv.hpp"
#include "nmg/scenario/layout_loader.h"

namespace nmg::launcher {

namespace {

// An --out file that cannot be created: bad input, like a missing feeder.
struct OutputFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Bad input (feeder file, taps, layout, an --out that cannot be created) is exit 2 with
// the reader's message, which names the file, line and element.
int guarded(const char* command, const std::function<void()>& body) {
  try {
    body();
    return 0;
  } catch (const network::DssError& e) {
    std::fprintf(stderr, "nmg %s: bad input: %s\n", command, e.what());
  } catch (const feeder::LayoutError& e) {
    std::fprintf(stderr, "nmg %s: bad input: %s\n", command, e.what());
  } catch (const InputError& e) {
    std::fprintf(stderr, "nmg %s: bad input: %s\n", command, e.what());
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "nmg %s: bad input: --taps: %s\n", command, e.what());
  } catch (const OutputFileError& e) {
    std::fprintf(stderr, "nmg %s: bad input: --out: %s\n", command, e.what());
  }
  return 2;
}

// Before any work: a folder or a missing parent folder is bad input, found at once.
void check_output(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw OutputFileError(path + " is a folder, not a file");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw OutputFileError("cannot write " + path + ": " + parent.string() + " is not a folder");
  }
}

network::Network read_feeder(const FeederOptions& opt) {
  check_output(opt.out);
  network::Network net = network::read_opendss(opt.feeder);
  if (!opt.taps.empty()) network::set_regulator_taps(net, network::parse_tap_steps(opt.taps));
  return net;
}

std::ofstream open_output(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw OutputFileError("cannot write " + path + ": " + std::strerror(errno));
  return out;
}

}  // namespace

int powerflow_command(const FeederOptions& opt) {
  return guarded("powerflow", [&] {
    powerflow::SolveOptions solve;
    solve.constant_impedance_loads = opt.constant_impedance;
    const powerflow::PowerFlowResult r = powerflow::solve(read_feeder(opt), solve);
    if (opt.line_to_line) powerflow::write_line_to_line_csv(r, opt.out);
    else powerflow::write_voltage_csv(r, opt.out);
    std::fprintf(stderr, "nmg powerflow: %zu node-phases, %d iterations, %.1f ms, written to %s\n",
                 r.voltages.size(), r.iterations, r.solve_seconds * 1e3, opt.out.c_str());
  });
}

int faultstudy_command(const FeederOptions& opt) {
  return guarded("faultstudy", [&] {
    const network::Network net = read_feeder(opt);
    const powerflow::ShortCircuitResult r = powerflow::short_circuit_study(net, {.r_fault_ohm = opt.r_fault_ohm});
    std::ofstream out = open_output(opt.out);  // after the study: bad input elsewhere leaves no empty file
    powerflow::write_fault_csv(r, out);
    out.close();
    if (!out) throw std::runtime_error("error writing " + opt.out);
    std::fprintf(stderr, "nmg faultstudy: %zu faults at %zu buses, %.1f ms, written to %s (format: docs/faultstudy.md)\n",
                 r.faults.size(), r.buses_studied, r.solve_seconds * 1e3, opt.out.c_str());
  });
}

int export_network_command(const FeederOptions& opt) {
  return guarded("export-network", [&] {
    network::Network net = read_feeder(opt);
    if (!opt.layout.empty()) net = feeder::build_nmg_network(std::move(net), load_nmg_layout(opt.layout)).network;
    feeder::write_network_json(feeder::describe_network(net), opt.out);
    std::fprintf(stderr, "nmg export-network: written to %s (format: docs/network_json.md)\n", opt.out.c_str());
  });
}

int validate_layout_command(const std::string& layout_file, const std::string& feeder_file) {
  return guarded("validate", [&] {
    const feeder::NmgLayout layout = load_nmg_layout(layout_file);
    const std::vector<feeder::LayoutProblem> problems = feeder::layout_problems(network::read_opendss(feeder_file), layout);
    if (!problems.empty()) throw feeder::LayoutError(layout, problems);
    std::printf("%s: valid on %s: %zu microgrids, %zu breakers, %zu communication edges\n", layout_file.c_str(),
                feeder_file.c_str(), layout.microgrids.size(), layout.breakers.size(),
                layout.communication_graph().size());
  });
}

}  // namespace nmg::launcher
