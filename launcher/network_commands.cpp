#include "network_commands.h"

#include <cstdio>
#include <functional>

#include "nmg/feeder/describe_network.hpp"
#include "nmg/feeder/layout_check.hpp"
#include "nmg/feeder/network_json.hpp"
#include "nmg/feeder/nmg_layout.hpp"
#include "nmg/feeder/nmg_network.hpp"
#include "nmg/network/dss_error.hpp"
#include "nmg/network/opendss_reader.hpp"
#include "nmg/network/regulators.hpp"
#include "nmg/powerflow/powerflow.hpp"
#include "nmg/powerflow/voltage_csv.hpp"

namespace nmg::launcher {

namespace {

// Bad input (feeder file, taps, layout) is exit 2 with the reader's message,
// which names the file, line and element.
int guarded(const char* command, const std::function<void()>& body) {
  try {
    body();
    return 0;
  } catch (const network::DssError& e) {
    std::fprintf(stderr, "nmg %s: bad input: %s\n", command, e.what());
  } catch (const feeder::LayoutError& e) {
    std::fprintf(stderr, "nmg %s: bad input: %s\n", command, e.what());
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "nmg %s: bad input: --taps: %s\n", command, e.what());
  }
  return 2;
}

network::Network read_feeder(const FeederOptions& opt) {
  network::Network net = network::read_opendss(opt.feeder);
  if (!opt.taps.empty()) network::set_regulator_taps(net, network::parse_tap_steps(opt.taps));
  return net;
}

}  // namespace

int powerflow_command(const FeederOptions& opt) {
  return guarded("powerflow", [&] {
    powerflow::SolveOptions solve;
    solve.constant_impedance_loads = opt.constant_impedance;
    const powerflow::PowerFlowResult r = powerflow::solve(read_feeder(opt), solve);
    powerflow::write_voltage_csv(r, opt.out);
    std::fprintf(stderr, "nmg powerflow: %zu node-phases, %d iterations, %.1f ms, written to %s\n",
                 r.voltages.size(), r.iterations, r.solve_seconds * 1e3, opt.out.c_str());
  });
}

int export_network_command(const FeederOptions& opt) {
  return guarded("export-network", [&] {
    network::Network net = read_feeder(opt);
    if (opt.nmg) net = feeder::build_nmg_network(std::move(net), feeder::default_nmg_layout()).network;
    feeder::write_network_json(feeder::describe_network(net), opt.out);
    std::fprintf(stderr, "nmg export-network: written to %s (format: docs/network_json.md)\n", opt.out.c_str());
  });
}

}  // namespace nmg::launcher
