#include "nmg/results/metrics_json.h"

#include <cmath>

namespace nmg::results {

namespace {

nlohmann::json number_or_null(std::optional<double> v) {
  if (!v || !std::isfinite(*v)) return nullptr;
  return *v;
}

nlohmann::json times_by_id(const TimeById& times) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [id, t] : times) j[std::to_string(id)] = number_or_null(t);
  return j;
}

nlohmann::json params_to_json(const MetricParams& p) {
  return {{"f_star_hz", p.f_star_hz},
          {"v_star_v", p.v_star_v},
          {"final_window_s", p.final_window_s},
          {"settle_after_connection_s", p.settle_after_connection_s},
          {"stable_max_freq_dev_hz", p.stable_max_freq_dev_hz},
          {"stable_max_v_dev_pu", p.stable_max_v_dev_pu},
          {"share_min_setpoint", p.share_min_setpoint}};
}

constexpr const char* kResultsFields[] = {
    "sync_time_s",        "sync_local_time_s", "breaker_close_time_s", "all_breakers_closed_time_s",
    "freq_dev_hz_final",  "p_share_error",     "p_share_error_rated",  "q_share_error",
    "p_circulating_w",    "q_circulating_var", "v_dev_pu_max_after_connection",
    "v_dev_pu_max_final", "stable",            "stable_reasons",       "metric_parameters",
    "closings",           "closings_total",    "closings_flagged",     "closings_failed_ieee1547",
    "closings_failed_table1", "closings_worst",
    "plot_error",         "results_error",     "results_wall_s"};

}  // namespace

nlohmann::json metrics_to_json(const Metrics& m, const MetricParams& p) {
  nlohmann::json j;
  j["sync_time_s"] = times_by_id(m.sync_time_s);
  j["sync_local_time_s"] = times_by_id(m.sync_local_time_s);
  j["breaker_close_time_s"] = times_by_id(m.breaker_close_time_s);
  j["all_breakers_closed_time_s"] = number_or_null(m.all_breakers_closed_time_s);
  j["freq_dev_hz_final"] = number_or_null(m.freq_dev_hz_final);
  j["p_share_error"] = number_or_null(m.p_share_error);
  j["p_share_error_rated"] = number_or_null(m.p_share_error_rated);
  j["q_share_error"] = number_or_null(m.q_share_error);
  j["p_circulating_w"] = number_or_null(m.p_circulating_w);
  j["q_circulating_var"] = number_or_null(m.q_circulating_var);
  j["v_dev_pu_max_after_connection"] = number_or_null(m.v_dev_pu_max_after_connection);
  j["v_dev_pu_max_final"] = number_or_null(m.v_dev_pu_max_final);
  j["stable"] = m.verdict.stable ? nlohmann::json(*m.verdict.stable) : nlohmann::json(nullptr);
  j["stable_reasons"] = m.verdict.reasons;
  j["metric_parameters"] = params_to_json(p);
  return j;
}

void replace_results_fields(nlohmann::json& summary, const nlohmann::json& fields) {
  if (!summary.is_object()) summary = nlohmann::json::object();
  for (const char* key : kResultsFields) summary.erase(key);
  summary.update(fields);
}

}  // namespace nmg::results
