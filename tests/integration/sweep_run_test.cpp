// `nmg sweep` end to end: a tiny sweep of the stand-in scenario in process,
// two runs at once, one point that fails the run's own validation; then the
// same command again, which must run nothing, and a grown sweep, which must
// run only its new point.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "nmg_process.h"

namespace nmg::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> fields_of(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char c : row) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

// Column name -> value, for each data row of sweep.csv.
std::vector<std::map<std::string, std::string>> sweep_table(const std::string& dir) {
  const auto rows = csv_rows(dir + "/sweep.csv");
  std::vector<std::map<std::string, std::string>> out;
  if (rows.empty()) return out;
  const auto header = fields_of(rows[0]);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = fields_of(rows[i]);
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < header.size() && k < f.size(); ++k) row[header[k]] = f[k];
    out.push_back(row);
  }
  return out;
}

std::string write_sweep(const std::string& dir, const std::string& periods, double duration_s = 2.0,
                        int timeout_s = 60) {
  // 2 s of the stand-in scenario: 180 ticks, well under a second in process.
  const std::string base = scenario_extending(source_path("configs/standin_7mg.yaml"), "sweep_base.yaml",
                                              "time: {duration_s: " + std::to_string(duration_s) + "}");
  const std::string file = dir + "/tiny_sweep.yaml";
  std::ofstream(file) << "name: tiny\nbase: " << base << "\nseeds: 1\ntimeout_s: " << timeout_s << "\nvary:\n"
                      << "  time.control_period_ms: " << periods << "\n";
  return file;
}

// The pids of processes whose command line holds `part`.
std::vector<pid_t> pids_with_argument(const std::string& part) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = read_text(e.path().string() + "/cmdline");
    for (char& c : cmdline) c = c == '\0' ? ' ' : c;
    if (cmdline.find(part) != std::string::npos) out.push_back(std::stoi(name));
  }
  return out;
}

TEST(Sweep, RunsEachPointRecordsAFailureAndResumes) {
  const std::string work = fresh_dir("sweep_tiny");
  const std::string out = work + "/out";
  // 0 is a number, so the sweep takes it; the run's own validation refuses it (>= 0.001).
  const std::string file = write_sweep(work, "[11.1, 22.2, 0]");
  const Finished first = run_nmg({"sweep", file, "--out", out, "--jobs", "2"}, std::chrono::seconds(60));
  ASSERT_EQ(first.exit_code, 0) << first.stderr_text;
  EXPECT_NE(first.stderr_text.find("3 runs (3 points x 1 seeds), 3 to run"), std::string::npos) << first.stderr_text;
  EXPECT_NE(first.stderr_text.find("3/3 runs done, 1 failed"), std::string::npos) << first.stderr_text;

  const auto table = sweep_table(out);
  ASSERT_EQ(table.size(), 3u) << read_text(out + "/sweep.csv");
  std::map<std::string, std::map<std::string, std::string>> by_period;
  for (const auto& row : table) by_period[row.at("time.control_period_ms")] = row;
  for (const char* p : {"11.1", "22.2"}) {
    const auto& row = by_period.at(p);
    EXPECT_EQ(row.at("status"), "ok") << p << ": " << row.at("reason");
    EXPECT_EQ(row.at("seed"), "1");
    EXPECT_GT(std::stod(row.at("wall_time_s")), 0.0);
    // The run's own summary says what its row says: 2 s simulated at the run's step.
    const nlohmann::json summary = read_json(out + "/runs/" + row.at("id") + "/summary.json");
    EXPECT_EQ(std::stod(row.at("sim_time_s")), summary.at("sim_time_s").get<double>());
    EXPECT_EQ(std::stoll(row.at("ticks_run")), summary.at("ticks_run").get<long long>());
    EXPECT_EQ(summary.at("ticks_run").get<long long>(), static_cast<long long>(2000.0 / std::stod(p)));
    EXPECT_TRUE(row.count("closings_worst.max_abs_angle_deg")) << "no closing figures";
    EXPECT_TRUE(fs::exists(out + "/runs/" + row.at("id") + "/run.yaml"));
  }
  const auto& bad = by_period.at("0");
  EXPECT_EQ(bad.at("status"), "failed");
  EXPECT_NE(bad.at("reason").find("bad input"), std::string::npos) << bad.at("reason");
  EXPECT_NE(bad.at("reason").find("control_period_ms"), std::string::npos) << bad.at("reason");
  EXPECT_TRUE(fs::exists(out + "/plots/ticks_run__vs__time.control_period_ms.png"));

  // The same command again: every run has a result, nothing runs, nothing changes.
  const auto summary_time = fs::last_write_time(out + "/runs/" + by_period.at("11.1").at("id") + "/summary.json");
  const std::string csv = read_text(out + "/sweep.csv");
  const Finished again = run_nmg({"sweep", file, "--out", out, "--jobs", "2"}, std::chrono::seconds(60));
  ASSERT_EQ(again.exit_code, 0) << again.stderr_text;
  EXPECT_NE(again.stderr_text.find("3 runs (3 points x 1 seeds), 0 to run"), std::string::npos) << again.stderr_text;
  EXPECT_EQ(fs::last_write_time(out + "/runs/" + by_period.at("11.1").at("id") + "/summary.json"), summary_time);
  EXPECT_EQ(read_text(out + "/sweep.csv"), csv);

  // A grown sweep: only its new point runs (the others keep their ids and scenarios).
  write_sweep(work, "[11.1, 22.2, 0, 33.3]");
  const Finished grown = run_nmg({"sweep", file, "--out", out}, std::chrono::seconds(60));
  ASSERT_EQ(grown.exit_code, 0) << grown.stderr_text;
  EXPECT_NE(grown.stderr_text.find("4 runs (4 points x 1 seeds), 1 to run"), std::string::npos) << grown.stderr_text;
  EXPECT_EQ(sweep_table(out).size(), 4u);
}

TEST(Sweep, ABadSweepFileIsExitTwoNamingTheFileAndField) {
  const std::string work = fresh_dir("sweep_bad");
  const std::string file = write_sweep(work, "[11.1, quick]");
  const Finished f = run_nmg({"sweep", file, "--out", work + "/out"});
  EXPECT_EQ(f.exit_code, 2) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find(file), std::string::npos) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("vary.time.control_period_ms"), std::string::npos) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("'quick' is not a number"), std::string::npos) << f.stderr_text;
  EXPECT_FALSE(fs::exists(work + "/out/plan.json"));  // nothing planned from a bad file
}

// An hour of simulated time: far longer than the tests wait.
constexpr double kLongRunS = 3600;

TEST(Sweep, ARunPastItsTimeoutIsKilledAndRecorded) {
  const std::string work = fresh_dir("sweep_timeout");
  const std::string file = write_sweep(work, "[11.1]", kLongRunS, 1);
  const Finished f = run_nmg({"sweep", file, "--out", work + "/out"}, std::chrono::seconds(30));
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const auto table = sweep_table(work + "/out");
  ASSERT_EQ(table.size(), 1u);
  EXPECT_EQ(table[0].at("status"), "timeout");
  EXPECT_NE(table[0].at("reason").find("timeout of 1 s"), std::string::npos) << table[0].at("reason");
  EXPECT_LT(std::stod(table[0].at("wall_time_s")), 5.0);
  EXPECT_TRUE(pids_with_argument(work + "/out/runs/").empty());
}

TEST(Sweep, AnInterruptEndsTheRunsAndLeavesThemToResume) {
  const std::string work = fresh_dir("sweep_interrupt");
  const std::string out = work + "/out";
  const std::string file = write_sweep(work, "[11.1, 22.2]", kLongRunS, 600);
  NmgProcess sweep({"sweep", file, "--out", out, "--jobs", "2"});
  // Both runs started: two `nmg run` children with the sweep folder in their arguments.
  std::vector<pid_t> children;
  for (int i = 0; i < 300 && children.size() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    children = pids_with_argument(out + "/runs/");
  }
  ASSERT_EQ(children.size(), 2u);
  kill(sweep.pid(), SIGINT);
  const Finished f = sweep.wait(std::chrono::seconds(20));
  EXPECT_EQ(f.exit_code, 1) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("interrupted"), std::string::npos) << f.stderr_text;
  for (pid_t p : children) EXPECT_FALSE(alive(p)) << p;
  EXPECT_TRUE(pids_with_argument(out + "/runs/").empty());
  // No result for either: both are pending, and run again next time.
  const auto table = sweep_table(out);
  ASSERT_EQ(table.size(), 2u);
  for (const auto& row : table) EXPECT_EQ(row.at("status"), "pending");
}

// The Slurm backend without Slurm: a stand-in sbatch on PATH records how it was called, and each
// array task is the written script run by bash with its SLURM_ARRAY_TASK_ID, as a node would.
TEST(Sweep, TheSlurmArrayRunsEachTaskAndCollectGathersThem) {
  const std::string work = fresh_dir("sweep_slurm");
  const std::string out = work + "/out";
  const std::string file = write_sweep(work, "[11.1, 22.2, 0]");
  const std::string bin = work + "/fake_bin";
  fs::create_directories(bin);
  std::ofstream(bin + "/sbatch") << "#!/bin/sh\necho \"$@\" > " << work << "/sbatch_args\necho Submitted batch job 42\n";
  fs::permissions(bin + "/sbatch", fs::perms::owner_all);
  const std::string old_path = std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin";
  setenv("PATH", (bin + ":" + old_path).c_str(), 1);
  const Finished submitted = run_nmg({"sweep", file, "--out", out, "--backend", "slurm"});
  setenv("PATH", old_path.c_str(), 1);
  ASSERT_EQ(submitted.exit_code, 0) << submitted.stderr_text;
  EXPECT_NE(submitted.stderr_text.find("Submitted batch job 42"), std::string::npos) << submitted.stderr_text;
  EXPECT_EQ(read_text(work + "/sbatch_args"), "--array=0-2 " + fs::absolute(out).string() + "/slurm/run_array.sh\n");
  ASSERT_EQ(csv_rows(out + "/slurm/runs.txt").size(), 3u);

  // Two of three tasks done: the third is pending.
  for (const char* task : {"0", "2"}) {
    const std::string command = "SLURM_ARRAY_TASK_ID=" + std::string(task) + " bash " + out + "/slurm/run_array.sh";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  const Finished collected = run_nmg({"sweep", "--collect", out});
  ASSERT_EQ(collected.exit_code, 0) << collected.stderr_text;
  const auto table = sweep_table(out);
  ASSERT_EQ(table.size(), 3u);
  EXPECT_EQ(table[0].at("status"), "ok") << table[0].at("reason");
  EXPECT_EQ(table[1].at("status"), "pending");
  EXPECT_EQ(table[2].at("status"), "failed");
  EXPECT_NE(table[2].at("reason").find("control_period_ms"), std::string::npos) << table[2].at("reason");

  // Resubmitting lists only the run without a result.
  const Finished again = run_nmg({"sweep", file, "--out", out, "--backend", "slurm", "--no-submit"});
  ASSERT_EQ(again.exit_code, 0) << again.stderr_text;
  EXPECT_EQ(read_text(out + "/slurm/runs.txt"), table[1].at("id") + "\n");
}

}  // namespace
}  // namespace nmg::test
