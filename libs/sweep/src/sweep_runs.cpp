#include "nmg/sweep/sweep_runs.h"

#include <stdexcept>

namespace nmg::sweep {

namespace {

std::string padded(std::size_t v, std::size_t width) {
  std::string s = std::to_string(v);
  return std::string(s.size() < width ? width - s.size() : 0, '0') + s;
}

}  // namespace

SweepPlan expand_runs(const SweepSpec& spec) {
  SweepPlan plan;
  plan.name = spec.name;
  plan.mode = spec.mode;
  plan.timeout_s = spec.timeout_s;
  std::size_t points = 1;
  for (const auto& f : spec.fields) {
    plan.fields.push_back(f.path);
    points *= f.values.size();
  }
  // Wide enough for every point, at least three digits so that ids sort as they list.
  const std::size_t width = std::max<std::size_t>(3, std::to_string(points > 0 ? points - 1 : 0).size());
  for (std::size_t p = 0; p < points; ++p) {
    FieldValues values(spec.fields.size());
    std::size_t rest = p;
    for (std::size_t k = spec.fields.size(); k-- > 0;) {
      const auto& f = spec.fields[k];
      values[k] = {f.path, f.values[rest % f.values.size()]};
      rest /= f.values.size();
    }
    for (std::int64_t seed : spec.seeds)
      plan.runs.push_back({"p" + padded(p, width) + "-s" + std::to_string(seed), p, seed, values});
  }
  return plan;
}

std::vector<std::string> run_arguments(const std::string& nmg, const std::string& run_dir, const SweepPlan& plan) {
  std::vector<std::string> argv{nmg, "run", run_dir + "/run.yaml", "--out", run_dir, "--quiet", "--no-plots"};
  if (plan.mode == RunMode::InProcess) argv.push_back("--in-process");
  return argv;
}

nlohmann::json plan_to_json(const SweepPlan& plan) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : plan.runs) {
    nlohmann::json values = nlohmann::json::array();
    for (const auto& v : r.values) values.push_back(v.second);
    runs.push_back({{"id", r.id}, {"point", r.point}, {"seed", r.seed}, {"values", values}});
  }
  return {{"name", plan.name}, {"mode", to_string(plan.mode)}, {"timeout_s", plan.timeout_s},
          {"fields", plan.fields}, {"runs", runs}};
}

SweepPlan plan_from_json(const nlohmann::json& j) {
  try {
    SweepPlan plan;
    plan.name = j.at("name").get<std::string>();
    plan.mode = j.at("mode").get<std::string>() == "dds" ? RunMode::Dds : RunMode::InProcess;
    plan.timeout_s = j.at("timeout_s").get<double>();
    plan.fields = j.at("fields").get<std::vector<std::string>>();
    for (const auto& r : j.at("runs")) {
      SweepRun run{r.at("id").get<std::string>(), r.at("point").get<std::size_t>(), r.at("seed").get<std::int64_t>(),
                   {}};
      const auto values = r.at("values").get<std::vector<std::string>>();
      if (values.size() != plan.fields.size()) throw std::runtime_error("run " + run.id + " has the wrong value count");
      for (std::size_t k = 0; k < values.size(); ++k) run.values.emplace_back(plan.fields[k], values[k]);
      plan.runs.push_back(std::move(run));
    }
    return plan;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not a sweep plan: ") + e.what());
  }
}

}  // namespace nmg::sweep
