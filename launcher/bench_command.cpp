#include "bench_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include <stdlib.h>

#include <nlohmann/json.hpp>

#include "nmg/core/input_file.h"
#include "nmg/core/percentile.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg/models/in_process_run.h"
#include "run_command.h"

namespace nmg::launcher {

namespace {

double percentile_us(const std::vector<std::int64_t>& v, double q) { return static_cast<double>(percentile(v, q)) * 1e-3; }

// The scenario with its duration replaced, as a variant file that extends it
// (every process of the run loads the same file).
std::string with_duration(const BenchOptions& opt) {
  check_input_file(opt.scenario_path, "scenario");  // before a variant that names it
  if (opt.duration_s <= 0.0) return opt.scenario_path;
  std::filesystem::create_directories(opt.work_dir);
  const std::string path = opt.work_dir + "/bench_scenario.yaml";
  std::ofstream(path) << "extends: " << std::filesystem::absolute(opt.scenario_path).string() << "\n"
                      << "time: {duration_s: " << opt.duration_s << "}\n";
  return path;
}

struct ExchangeTiming {
  double median_us = 0, p99_us = 0;
};

// One DDS run of the scenario into out_dir and the plant's per-tick exchange timing.
// `what` names the run: plain, secure or test hosts.
std::optional<ExchangeTiming> dds_run(const BenchOptions& opt, const std::string& scenario_path,
                                      const std::string& out_dir, const std::string& what) {
  RunOptions run;
  run.scenario_path = scenario_path;
  run.out_dir = out_dir;
  run.bin_dir = opt.bin_dir;
  run.quiet = true;
  run.secure = what == "secure";
  run.hosts = what == "test hosts" ? "netns" : "single";
  if (run_scenario(run) != 0) {
    std::fprintf(stderr, "nmg bench-lockstep: the %s DDS run did not complete (see %s)\n", what.c_str(),
                 out_dir.c_str());
    return std::nullopt;
  }
  std::ifstream timing_file(out_dir + "/plant_timing.json");
  const auto timing = nlohmann::json::parse(timing_file);
  return ExchangeTiming{timing["exchange_median_us"], timing["exchange_p99_us"]};
}

int bench_in(const BenchOptions& opt) {
  const std::string scenario_path = with_duration(opt);
  const Scenario s = load_scenario(scenario_path);
  const auto plain = dds_run(opt, scenario_path, opt.work_dir, "plain");
  if (!plain) return 1;
  const double dds_median = plain->median_us, dds_p99 = plain->p99_us;
  // The same run with DDS-Security (docs/security.md), in its own folder.
  std::optional<ExchangeTiming> secure;
  if (opt.secure) {
    secure = dds_run(opt, scenario_path, opt.work_dir + "/secure", "secure");
    if (!secure) return 1;
  }
  // The same run across test hosts: UDP over veth pairs and a bridge instead of shared memory.
  std::optional<ExchangeTiming> hosts;
  if (opt.netns_hosts) {
    hosts = dds_run(opt, scenario_path, opt.work_dir + "/netns", "test hosts");
    if (!hosts) return 1;
  }

  // The same cores and models without DDS (no files written).
  const models::InProcessStats in_process = models::run_in_process(s, "", 0);
  const double ip_median = percentile_us(in_process.tick_ns, 0.5), ip_p99 = percentile_us(in_process.tick_ns, 0.99);

  std::printf("lockstep exchange per tick: %zu agents, %zu relays, %lld ticks, scenario %s\n", s.ibrs.size(),
              s.breakers.size(), static_cast<long long>(in_process.ticks), opt.scenario_path.c_str());
  std::printf("  %-22s median %9.1f us   p99 %9.1f us\n", "DDS (separate procs)", dds_median, dds_p99);
  std::printf("  %-22s median %9.1f us   p99 %9.1f us\n", "in-process, no DDS", ip_median, ip_p99);
  std::printf("  ratio DDS / in-process: median %.0fx, p99 %.0fx\n", dds_median / std::max(ip_median, 1e-3),
              dds_p99 / std::max(ip_p99, 1e-3));
  std::printf("  goal: DDS median <= 1000 us on 2 cores: %s\n", dds_median <= 1000.0 ? "met" : "NOT met");
  if (secure) {
    std::printf("  %-22s median %9.1f us   p99 %9.1f us\n", "DDS-Security", secure->median_us, secure->p99_us);
    std::printf("  ratio secure / plain DDS: median %.2fx, p99 %.2fx\n", secure->median_us / std::max(dds_median, 1e-3),
                secure->p99_us / std::max(dds_p99, 1e-3));
  }
  if (hosts) {
    std::printf("  %-22s median %9.1f us   p99 %9.1f us\n", "test hosts (UDP)", hosts->median_us, hosts->p99_us);
    std::printf("  ratio test hosts / one host: median %.2fx, p99 %.2fx\n",
                hosts->median_us / std::max(dds_median, 1e-3), hosts->p99_us / std::max(dds_p99, 1e-3));
  }
  return 0;
}

// A fresh folder of this bench's own: nmg-bench-lockstep-XXXXXX under $TMPDIR.
std::string fresh_work_dir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "nmg-bench-lockstep-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a folder under " + pattern);
  return pattern;
}

}  // namespace

int bench_lockstep(const BenchOptions& opt) {
  if (!opt.work_dir.empty()) return bench_in(opt);
  BenchOptions in_scratch = opt;
  in_scratch.work_dir = fresh_work_dir();
  const int code = bench_in(in_scratch);
  std::error_code ec;
  std::filesystem::remove_all(in_scratch.work_dir, ec);
  return code;
}

}  // namespace nmg::launcher
