// nmg: the launcher and the user's entry point. Each subcommand is wiring to
// a function of its own file.
#include <cstdio>
#include <filesystem>
#include <limits>

#include <CLI/CLI.hpp>

#include "nmg/core/input_error.h"
#include "nmg/models/model_checks.h"
#include "nmg/scenario/scenario_loader.h"
#include "bench_command.h"
#include "clean_command.h"
#include "fault_command.h"
#include "launch_plan.h"
#include "network_commands.h"
#include "node_command.h"
#include "plan_command.h"
#include "params_command.h"
#include "report_command.h"
#include "run_command.h"
#include "served_load_command.h"
#include "sweep_command.h"

namespace {

std::string own_dir() { return std::filesystem::canonical("/proc/self/exe").parent_path().string(); }

// With `plan`, also the command line of each process `nmg run` would start (docs/scenario.md).
int validate(const std::string& path, bool plan) {
  const nmg::Scenario s = nmg::load_scenario(path);
  nmg::models::check_models(s);
  std::printf("%s: valid: '%s', %zu microgrids, %zu IBRs, %zu breakers, %lld control ticks of %.3f ms\n",
              path.c_str(), s.name.c_str(), s.microgrids.size(), s.ibrs.size(), s.breakers.size(),
              static_cast<long long>(s.last_tick()), static_cast<double>(s.time.control_period_ns) * 1e-6);
  if (!plan) return 0;
  namespace l = nmg::launcher;
  l::RunValues values;
  values.bin_dir = own_dir();
  values.scenario = std::filesystem::absolute(path).string();
  for (const l::LaunchEntry& e : l::make_launch_plan(s)) {
    std::printf("%s (restart: %s): %s\n", nmg::to_string(e.who).c_str(), l::to_string(e.restart).c_str(),
                l::joined(l::command_line(e, values)).c_str());
  }
  std::printf("a replacement (restart: on_request) appends: %s\n",
              l::joined(l::replacement_arguments("<participant-id>")).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nmg: distributed co-simulation of an islanded network of microgrids.\n"
               "Exit codes: 0 run completed, 1 run failed or interrupted, 2 bad input."};
  app.require_subcommand(1);

  nmg::launcher::RunOptions run;
  run.bin_dir = own_dir();
  auto* run_cmd = app.add_subcommand("run", "Start the plant, one agent per IBR and one relay per breaker as "
                                            "separate processes, supervise them and collect their outputs in --out");
  run_cmd->add_option("scenario", run.scenario_path, "scenario YAML file")->required();
  run_cmd->add_option("--out", run.out_dir, "output folder (created; earlier outputs in it are replaced)")->required();
  run_cmd->add_flag("--in-process", run.in_process,
                    "run every core in this one process without DDS (reference; same outputs as a lockstep run)");
  run_cmd->add_option("--domain", run.domain_id, "DDS domain id (default: the scenario's, else a free one)")
      ->check(CLI::Range(0, 232));
  run_cmd->add_option("--wall-timeout", run.wall_timeout_s, "stop the run after this many wall seconds (0: never)");
  run_cmd->add_option("--bin-dir", run.bin_dir, "folder of the plant, ibr_agent and breaker_relay executables");
  run_cmd->add_flag("--quiet", run.quiet, "no progress line or closing line");
  run_cmd->add_flag_callback("--no-plots", [&run] { run.plots = false; },
                    "results without fig6.png and comtrade/ (most of the results stage's time; sweeps pass it; "
                    "`nmg report DIR` draws them later)");
  run_cmd->add_flag("--secure", run.secure,
                    "DDS-Security for this run, as `security: {enabled: true}` in the scenario (docs/security.md)");
  run_cmd->add_option("--hosts", run.hosts,
                      "netns: every process on a test host of its own (a network namespace, UDPv4 over a bridge), as "
                      "`hosts: {mode: netns}` in the scenario; needs root (docs/deployment.md); single: all on this "
                      "host (default: the scenario's hosts.mode)")
      ->check(CLI::IsMember({"netns", "single"}));

  std::string validate_path;
  auto* validate_cmd = app.add_subcommand("validate", "Check a scenario file without running it");
  validate_cmd->add_option("scenario", validate_path, "scenario YAML file (with --feeder: an NMG layout file)")->required();
  std::string validate_feeder;
  validate_cmd->add_option("--feeder", validate_feeder, "check the file as an NMG layout laid over this OpenDSS feeder "
                                                        "(docs/feeder.md, \"The NMG layout\")")
      ->check(CLI::ExistingFile);
  bool validate_plan = false;
  validate_cmd->add_flag("--plan", validate_plan,
                         "also print the launch plan: each process `nmg run` starts, its restart policy and its "
                         "command line (<out>, <domain>, ... are known at run start)");

  nmg::launcher::BenchOptions bench;
  bench.bin_dir = run.bin_dir;
  bench.scenario_path = std::filesystem::path(run.bin_dir).parent_path().parent_path().parent_path() /
                        "configs/standin_7mg.yaml";
  auto* bench_cmd = app.add_subcommand("bench-lockstep",
                                       "Print the per-tick cost (median, p99) of the lockstep exchange over DDS "
                                       "and its ratio to the same run in one process without DDS");
  bench_cmd->add_option("scenario", bench.scenario_path, "scenario (default: configs/standin_7mg.yaml)");
  bench_cmd->add_option("--work-dir", bench.work_dir, "output folder of the DDS runs, kept (default: a fresh one, removed)");
  bench_cmd->add_option("--duration-s", bench.duration_s,
                        "simulated seconds of both runs, 0 for the scenario's own (default 30: the first few "
                        "hundred ticks after start-up are slower)")
      ->check(CLI::NonNegativeNumber);
  bench_cmd->add_flag("--secure", bench.secure,
                      "also the same run with DDS-Security, and the per-tick ratio secure / plain (docs/security.md)");
  bench_cmd->add_option_function<std::string>(
             "--hosts", [&bench](const std::string&) { bench.netns_hosts = true; },
             "netns: also the same run across test hosts (UDPv4 between network namespaces), and the per-tick "
             "ratio test hosts / one host; needs root (docs/deployment.md)")
      ->check(CLI::IsMember({"netns"}));

  nmg::launcher::FeederOptions pf;
  auto* pf_cmd = app.add_subcommand("powerflow", "Solve the feeder in phasor steady state (grid-connected, regulators "
                                                 "at fixed taps) and write every node-phase voltage as CSV: "
                                                 "bus,phase,v_pu,angle_deg");
  pf_cmd->add_option("feeder", pf.feeder, "OpenDSS master file")->required()->check(CLI::ExistingFile);
  pf_cmd->add_option("--taps", pf.taps, "fixed regulator taps, e.g. creg1a=7,creg2a=-1 (default: the file's)");
  pf_cmd->add_flag("--constant-impedance", pf.constant_impedance, "every load as constant impedance");
  pf_cmd->add_flag("--line-to-line", pf.line_to_line,
                   "write line-to-line voltages instead (bus,phases,v_pu,angle_deg; phases 1-2, 2-3, 3-1; pu of the "
                   "bus's line-to-line base)");
  pf_cmd->add_option("--out", pf.out, "CSV file to write")->required();

  nmg::launcher::FeederOptions fs;
  auto* fs_cmd = app.add_subcommand("faultstudy", "Short-circuit study of the grid-connected feeder (source impedance, "
                                                  "regulators at fixed taps, no loads): 3ph, LL and SLG fault currents "
                                                  "at every bus as CSV: bus,fault,phases,phase,i_a,angle_deg "
                                                  "(docs/faultstudy.md)");
  fs_cmd->add_option("feeder", fs.feeder, "OpenDSS master file")->required()->check(CLI::ExistingFile);
  fs_cmd->add_option("--taps", fs.taps, "fixed regulator taps, e.g. creg1a=7,creg2a=-1 (default: the file's)");
  fs_cmd->add_option("--r-fault-ohm", fs.r_fault_ohm, "fault resistance from each faulted phase to the fault point "
                                                      "(default 0: bolted)")
      ->check(CLI::NonNegativeNumber);
  fs_cmd->add_option("--out", fs.out, "CSV file to write")->required();

  nmg::launcher::FeederOptions ex;
  auto* ex_cmd = app.add_subcommand("export-network", "Write the assembled network (nodes; branches with R, L, C; "
                                                      "switch states; sources; loads) as JSON (docs/network_json.md)");
  ex_cmd->add_option("feeder", ex.feeder, "OpenDSS master file")->required()->check(CLI::ExistingFile);
  ex_cmd->add_option("--taps", ex.taps, "fixed regulator taps (default: the file's)");
  ex_cmd->add_option("--layout", ex.layout, "the islanded NMG of this layout file (configs/ieee123/nmg7_layout.yaml, "
                                            "docs/feeder.md) with its breakers and inverter slots")
      ->check(CLI::ExistingFile);
  ex_cmd->add_option("--out", ex.out, "JSON file to write")->required();

  nmg::launcher::FaultCommandOptions fault;
  auto* fault_cmd = app.add_subcommand("fault", "A fault on demand against a running NMG: kill, pause or resume an "
                                                "agent or relay, restart a dead agent, or short a bus the scenario "
                                                "declared in fault_points (docs/faults.md)");
  fault_cmd->add_option("dir", fault.dir, "the running run's --out folder")->required();
  fault_cmd->add_option("action", fault.action, "kill | pause | resume | restart | short")->required();
  fault_cmd->add_option("process", fault.process, "agent<i> or relay<b> (not with short)");
  fault_cmd->add_option("--bus", fault.short_fault.bus, "short: the bus, one of the scenario's fault_points");
  fault_cmd->add_option("--phases", fault.short_fault.phases, "short: faulted phases, g to ground (ag, bc, abg, abc)");
  fault_cmd->add_option("--r-ohm", fault.short_fault.r_ohm, "short: each phase to the fault point, ohm (default 0)");
  double short_r_ground_ohm = 0.0, short_duration_s = 0.0;
  auto* r_ground_opt =
      fault_cmd->add_option("--r-ground-ohm", short_r_ground_ohm, "short: fault point to ground, ohm (with g)");
  auto* duration_opt = fault_cmd->add_option("--duration-s", short_duration_s,
                                             "short: how long it stays on (default: to the end of the run)");

  nmg::launcher::ServedLoadOptions served;
  auto* served_cmd = app.add_subcommand("served-load", "Print each islanded microgrid's served load at V* and f* "
                                                       "(the paper's P*, Q*) from the phasor power flow of the "
                                                       "scenario's plant circuit");
  served_cmd->add_option("scenario", served.scenario, "scenario YAML file with an EMT plant")->required();

  nmg::launcher::ParamsOptions params;
  auto* params_cmd = app.add_subcommand("params", "Print every declared scenario parameter (key, unit, default, range, "
                                                  "meaning) as Markdown, or rewrite those tables in a docs file");
  params_cmd->add_option("section", params.section, "one section, e.g. agents.paper (default: all)");
  params_cmd->add_option("--update-docs", params.update_docs,
                         "rewrite the <!-- parameters: SECTION --> tables of this Markdown file");

  nmg::launcher::ReportOptions report;
  auto* report_cmd = app.add_subcommand("report", "Recompute an earlier run's results in its folder: timeseries.csv, "
                                                  "the metrics in summary.json, fig6.png and comtrade/ "
                                                  "(docs/outputs.md), and print a short summary");
  report_cmd->add_option("dir", report.dir, "the run's output folder (what --out named)")->required();
  report_cmd->add_flag_callback("--no-plots", [&report] { report.plots = false; }, "metrics and timeseries.csv only");

  nmg::launcher::SweepOptions sweep;
  sweep.bin_dir = run.bin_dir;
  auto* sweep_cmd = app.add_subcommand("sweep", "Run a base scenario over varied fields and seeds (docs/sweeps.md): "
                                                "each run in DIR/runs/<id>/, one row each in DIR/sweep.csv, plots in "
                                                "DIR/plots/; the same command again resumes");
  sweep_cmd->add_option("sweep", sweep.sweep_file, "sweep YAML file");
  sweep_cmd->add_option("--out", sweep.out_dir, "sweep folder (created; runs with a result in it are not run again)");
  sweep_cmd->add_option("--backend", sweep.backend, "local (default): runs on this machine; slurm: a job array")
      ->check(CLI::IsMember({"local", "slurm"}));
  sweep_cmd->add_option("--jobs", sweep.jobs, "local: runs at once (default 1)")->check(CLI::Range(1, 1024));
  sweep_cmd->add_flag("--retry-failed", sweep.retry_failed, "run again the runs that failed or timed out");
  sweep_cmd->add_option("--collect", sweep.collect_dir,
                        "gather the results in this sweep folder into sweep.csv and plots/ (after a Slurm job)");
  sweep_cmd->add_flag("--no-submit", sweep.no_submit, "slurm: write DIR/slurm/ but do not call sbatch");
  sweep_cmd->add_option("--slurm-cpus", sweep.slurm.cpus_per_task, "slurm: --cpus-per-task of each run (default 1)")
      ->check(CLI::Range(1, 1024));
  sweep_cmd->add_option("--slurm-mem", sweep.slurm.mem, "slurm: --mem of each run (default 2G)");
  sweep_cmd->add_option("--slurm-partition", sweep.slurm.partition, "slurm: --partition (default: the cluster's)");
  sweep_cmd->add_option("--slurm-max-parallel", sweep.slurm.max_parallel,
                        "slurm: at most this many tasks at once (the array's %N; default: no limit)")
      ->check(CLI::NonNegativeNumber);

  nmg::launcher::CleanOptions clean;
  auto* clean_cmd = app.add_subcommand("clean", "Remove what killed runs left on this machine: the network namespaces, "
                                                "bridge and veth pairs of their test hosts (docs/deployment.md)");
  clean_cmd->add_option("--domain", clean.domain_id, "only this DDS domain's, even if a run still holds it")
      ->check(CLI::Range(0, 232));

  nmg::launcher::NodeOptions node;
  node.bin_dir = run.bin_dir;
  auto* node_cmd = app.add_subcommand("node", "Run one process of a run on its own, for runs across machines: it joins "
                                              "the other nodes by DDS domain id, over UDPv4 to --peers; the plant "
                                              "stays the time master (docs/deployment.md; `nmg plan` prints the "
                                              "commands)");
  node_cmd->add_option("process", node.process, "plant | agent | relay")->required();
  node_cmd->add_option("number", node.id, "agent: the IBR id, relay: the breaker id");
  node_cmd->add_option("--scenario", node.scenario_path, "scenario YAML file, the same on every machine")->required();
  node_cmd->add_option("--domain", node.domain_id, "the run's DDS domain id, the same on every machine")
      ->required()
      ->check(CLI::Range(0, 232));
  node_cmd->add_option("--peers", node.peers,
                       "the run's machines, comma-separated: an IPv4 address stands for every participant port of "
                       "the run there, address:port for one; DDS then uses unicast UDPv4 only (default: this machine "
                       "only, loopback and shared memory)")
      ->delimiter(',');
  node_cmd->add_option("--address", node.address, "with --peers: this machine's IPv4 address, the only one DDS uses");
  node_cmd->add_option("--out", node.out_dir, "output folder (default: nmg-node-<domain>, shared by the nodes of a "
                                              "run on one machine; outputs of the same process are replaced)");
  node_cmd->add_option("--run-token", node.run_token,
                       "12 hex digits, the same on every node (`nmg plan` makes one): only the run's own writers "
                       "count (default: none, every writer counts)");
  node_cmd->add_option("--startup-timeout-ms", node.startup_timeout_ms,
                       "give up and exit 1 when the run's other processes are not all found within this time "
                       "(default: the scenario's dds.startup_timeout_ms, 60000)")
      ->check(CLI::Range(std::int64_t{10}, std::numeric_limits<std::int64_t>::max() / 1'000'000));

  nmg::launcher::PlanOptions plan;
  plan.nmg = std::filesystem::canonical("/proc/self/exe").string();
  auto* plan_cmd = app.add_subcommand("plan", "Print the `nmg node` command for every process of a run across "
                                              "machines, from a hosts.yaml that maps plant, agent<i>, relay<b> to "
                                              "IPv4 addresses (docs/deployment.md)");
  plan_cmd->add_option("scenario", plan.scenario_path, "scenario YAML file")->required();
  plan_cmd->add_option("--hosts", plan.hosts_path, "hosts.yaml: every process name to its machine's address")
      ->required();
  plan_cmd->add_option("--domain", plan.domain_id, "the run's DDS domain id (default: the scenario's dds.domain_id)")
      ->check(CLI::Range(0, 232));
  plan_cmd->add_option("--out", plan.out_dir, "each node's output folder (default: the node's own)");
  plan_cmd->add_option("--nmg", plan.nmg, "the nmg executable on the machines (default: this one's path)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*run_cmd) return nmg::launcher::run_scenario(run);
    if (*validate_cmd && !validate_feeder.empty()) {
      return nmg::launcher::validate_layout_command(validate_path, validate_feeder);
    }
    if (*validate_cmd) return validate(validate_path, validate_plan);
    if (*bench_cmd) return nmg::launcher::bench_lockstep(bench);
    if (*pf_cmd) return nmg::launcher::powerflow_command(pf);
    if (*fs_cmd) return nmg::launcher::faultstudy_command(fs);
    if (*ex_cmd) return nmg::launcher::export_network_command(ex);
    if (*fault_cmd) {
      if (r_ground_opt->count() > 0) fault.short_fault.r_ground_ohm = short_r_ground_ohm;
      if (duration_opt->count() > 0) fault.short_fault.duration_s = short_duration_s;
      return nmg::launcher::fault_command(fault);
    }
    if (*served_cmd) return nmg::launcher::served_load_command(served);
    if (*report_cmd) return nmg::launcher::report_command(report);
    if (*params_cmd) return nmg::launcher::params_command(params);
    if (*sweep_cmd) return nmg::launcher::sweep_command(sweep);
    if (*clean_cmd) return nmg::launcher::clean_command(clean);
    if (*node_cmd) return nmg::launcher::node_command(node);
    if (*plan_cmd) return nmg::launcher::plan_command(plan);
  } catch (const nmg::InputError& e) {
    std::fprintf(stderr, "nmg: bad input: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nmg: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
