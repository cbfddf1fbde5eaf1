// The sweep file: read, expanded, and refused with the file and the field named.
#include <gtest/gtest.h>

#include <set>

#include "nmg/core/input_error.h"
#include "nmg/sweep/sweep_runs.h"
#include "nmg/sweep/sweep_spec.h"
#include "nmg/sweep/sweep_values.h"
#include "sweep_test_files.h"

namespace nmg::sweep {
namespace {

using test::TempFolder;

std::string base() { return test::source_path("configs/standin_7mg.yaml"); }

std::string sweep_text(const std::string& rest) { return "base: " + base() + "\n" + rest; }

// The InputError of loading `text`, as "file|field|problem".
std::string refusal(const TempFolder& dir, const std::string& text) {
  const std::string file = dir.write("bad.yaml", text);
  try {
    load_sweep(file);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    return e.field() + "|" + e.problem();
  }
  return "accepted";
}

TEST(SweepValues, RangesHitTheirEndsWithoutBinaryNoise) {
  EXPECT_EQ(range_values(0, 1, 0.1), (std::vector<std::string>{"0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7",
                                                               "0.8", "0.9", "1"}));
  EXPECT_EQ(range_values(250, 1000, 300), (std::vector<std::string>{"250", "550", "850"}));  // 1150 is past the end
  EXPECT_THROW(range_values(0, 1, 0), std::invalid_argument);
  EXPECT_THROW(range_values(1, 0, 0.1), std::invalid_argument);
  EXPECT_THROW(range_values(0, 1e9, 1e-3, 1000), std::invalid_argument);
}

TEST(SweepValues, SamplesAreReproducibleAndInRange) {
  const auto a = sample_values(50, 5, 20, 7);
  EXPECT_EQ(a, sample_values(50, 5, 20, 7));
  EXPECT_NE(a, sample_values(50, 5, 20, 8));
  std::set<std::string> distinct(a.begin(), a.end());
  EXPECT_GT(distinct.size(), 45u);
  double lo = 1e9, hi = -1e9;
  for (const auto& v : a) {
    lo = std::min(lo, std::stod(v));
    hi = std::max(hi, std::stod(v));
  }
  EXPECT_GE(lo, 5.0);
  EXPECT_LT(hi, 20.0);
  // Spread over the interval, not stuck in one corner of it.
  EXPECT_LT(lo, 8.0);
  EXPECT_GT(hi, 17.0);
}

TEST(SweepSpec, ReadsListsRangesSamplesSeedsAndMode) {
  TempFolder dir;
  const std::string file = dir.write("s.yaml", sweep_text(R"(name: loss study
mode: dds
seeds: 3
timeout_s: 60
vary:
  communication.agent_link.loss: [0.0, 0.25]
  communication.t_com_ms: {from: 500, to: 1000, step: 250}
  time.control_period_ms: {samples: 2, min: 5, max: 20, seed: 4}
)"));
  const SweepSpec s = load_sweep(file);
  EXPECT_EQ(s.name, "loss study");
  EXPECT_EQ(s.mode, RunMode::Dds);
  EXPECT_EQ(s.seeds, (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(s.timeout_s, 60);
  ASSERT_EQ(s.fields.size(), 3u);
  EXPECT_EQ(s.fields[0].path, "communication.agent_link.loss");
  EXPECT_EQ(s.fields[0].values, (std::vector<std::string>{"0.0", "0.25"}));
  EXPECT_EQ(s.fields[1].values, (std::vector<std::string>{"500", "750", "1000"}));
  EXPECT_EQ(s.fields[2].values, sample_values(2, 5, 20, 4));
  EXPECT_EQ(s.base, base());
}

TEST(SweepSpec, DefaultsToOneSeedInProcess) {
  TempFolder dir;
  const SweepSpec s = load_sweep(dir.write("s.yaml", sweep_text("vary:\n  communication.t_com_ms: [500]\n")));
  EXPECT_EQ(s.mode, RunMode::InProcess);
  EXPECT_EQ(s.seeds, std::vector<std::int64_t>{1});
  EXPECT_EQ(s.name, "s");
}

// The studies docs/studies.md reports: each file valid with its base, and as many runs as the
// document says were run (a file edited without rerunning the study would differ).
TEST(SweepSpec, TheShippedStudiesAreValidAndAsLargeAsTheirReport) {
  const std::pair<const char*, std::size_t> studies[] = {
      {"configs/sweep_study_control_step.yaml", 12},
      {"configs/sweep_study_tcom_latency.yaml", 20},
      {"configs/sweep_study_link_loss.yaml", 120}};
  for (const auto& [file, runs] : studies) {
    const SweepSpec s = load_sweep(test::source_path(file));
    EXPECT_EQ(expand_runs(s).runs.size(), runs) << file;
  }
}

TEST(SweepSpec, RefusesUnknownFieldsAndWrongTypesNamingThem) {
  TempFolder dir;
  EXPECT_NE(refusal(dir, sweep_text("vary:\n  communication.t_com: [500]\n")).find("vary.communication.t_com"),
            std::string::npos);
  EXPECT_NE(refusal(dir, sweep_text("vary:\n  communication.t_com: [500]\n")).find("no field of the base scenario"),
            std::string::npos);
  const std::string type = refusal(dir, sweep_text("vary:\n  communication.t_com_ms: [500, often]\n"));
  EXPECT_NE(type.find("vary.communication.t_com_ms"), std::string::npos) << type;
  EXPECT_NE(type.find("'often' is not a number"), std::string::npos) << type;
  EXPECT_NE(refusal(dir, sweep_text("vary:\n  time.mode: [lockstep, sometimes]\n")).find("not one of"),
            std::string::npos);
  EXPECT_NE(refusal(dir, sweep_text("vary:\n  seed: [1, 2]\n")).find("seeds:"), std::string::npos);
  EXPECT_NE(refusal(dir, sweep_text("vary:\n  communication: [1]\n")).find("section"), std::string::npos);
}

TEST(SweepSpec, RefusesMalformedSweepFiles) {
  TempFolder dir;
  EXPECT_NE(refusal(dir, "vary: {}\n").find("base"), std::string::npos);
  EXPECT_NE(refusal(dir, "base: nowhere.yaml\n").find("does not exist"), std::string::npos);
  EXPECT_NE(refusal(dir, sweep_text("bogus: 1\n")).find("bogus"), std::string::npos);
  EXPECT_NE(refusal(dir, sweep_text("mode: cluster\n")).find("in-process or dds"), std::string::npos);
  EXPECT_NE(refusal(dir, sweep_text("seeds: 0\n")).find("seeds"), std::string::npos);
  EXPECT_NE(refusal(dir, sweep_text("seeds: [3, 5, 3]\n")).find("seeds[2] (line 2)|seed 3 is listed twice"),
            std::string::npos);
  EXPECT_NE(refusal(dir, sweep_text("vary:\n  time.duration_s: []\n")).find("at least one"), std::string::npos);
  EXPECT_NE(refusal(dir, sweep_text("vary:\n  time.duration_s: {from: 1, to: 0, step: 1}\n")).find("to"),
            std::string::npos);
  EXPECT_NE(refusal(dir, sweep_text("vary:\n  time.duration_s: {from: 1, step: 1}\n")).find("to"), std::string::npos);
  EXPECT_NE(refusal(dir, sweep_text("vary:\n  time.duration_s: 3\n")).find("must be a list"), std::string::npos);
  EXPECT_NE(refusal(dir, sweep_text("vary:\n  time..duration_s: [1]\n")).find("empty step"), std::string::npos);
  EXPECT_NE(refusal(dir, "base: [\n").find("YAML"), std::string::npos);
}

TEST(SweepSpec, RefusesAnInvalidBaseNamingTheBase) {
  TempFolder dir;
  const std::string bad_base = dir.write("base.yaml", "name: broken\ntime: {control_period_ms: -1}\n");
  const std::string file = dir.write("s.yaml", "base: base.yaml\n");
  try {
    load_sweep(file);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad_base), std::string::npos) << e.what();
  }
}

TEST(SweepRuns, ExpandsEveryPointWithEverySeed) {
  SweepSpec spec;
  spec.name = "x";
  spec.seeds = {1, 7};
  spec.fields = {{"a", {"1", "2", "3"}}, {"b", {"x", "y"}}};
  const SweepPlan plan = expand_runs(spec);
  ASSERT_EQ(plan.runs.size(), 12u);
  std::set<std::string> ids;
  std::set<std::vector<std::string>> combos;
  for (const auto& r : plan.runs) {
    ids.insert(r.id);
    combos.insert({r.values[0].second, r.values[1].second, std::to_string(r.seed)});
  }
  EXPECT_EQ(ids.size(), 12u);
  EXPECT_EQ(combos.size(), 12u);  // every combination once
  EXPECT_EQ(plan.runs[0].id, "p000-s1");
  EXPECT_EQ(plan.runs[1].id, "p000-s7");
  EXPECT_EQ(plan.runs[2].values[1].second, "y");  // the last field changes fastest
  EXPECT_EQ(plan.runs[11].id, "p005-s7");
  const SweepPlan back = plan_from_json(plan_to_json(plan));
  ASSERT_EQ(back.runs.size(), plan.runs.size());
  EXPECT_EQ(back.runs[5].id, plan.runs[5].id);
  EXPECT_EQ(back.runs[5].values, plan.runs[5].values);
  EXPECT_EQ(back.fields, plan.fields);
}

TEST(SweepRuns, TheRunCommandIsInProcessUnlessTheModeIsDdsAndDrawsNoPlots) {
  SweepPlan plan;
  plan.timeout_s = 90;
  const auto in_process = run_arguments("/bin/nmg", "/d/runs/p000-s1", plan);
  EXPECT_EQ(in_process, (std::vector<std::string>{"/bin/nmg", "run", "/d/runs/p000-s1/run.yaml", "--out",
                                                  "/d/runs/p000-s1", "--quiet", "--no-plots", "--in-process"}));
  plan.mode = RunMode::Dds;
  const auto dds = run_arguments("/bin/nmg", "/d/runs/p000-s1", plan);
  EXPECT_EQ(dds, std::vector<std::string>(in_process.begin(), in_process.end() - 1));
}

}  // namespace
}  // namespace nmg::sweep
