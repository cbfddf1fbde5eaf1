#pragma once
// The physical metrics of a run (docs/outputs.md, "Metrics"): when the IBRs
// synchronized and the breakers closed, and how well frequency, voltage and
// power sharing are restored at the end of the run.
#include <optional>

#include "nmg/results/first_times.h"
#include "nmg/results/metric_params.h"
#include "nmg/results/run_tables.h"
#include "nmg/results/stability.h"
#include "nmg/scenario/scenario.h"

namespace nmg::results {

struct Metrics {
  TimeById sync_time_s;           // first agent `sync` = 1, per IBR
  TimeById sync_local_time_s;     // first agent `sync_local` = 1, per IBR
  TimeById breaker_close_time_s;  // first time closed, per breaker
  std::optional<double> all_breakers_closed_time_s;
  std::optional<double> freq_dev_hz_final;              // max |f - f*| in the final window
  std::optional<double> p_share_error;                  // max spread of P_i / P_i* in the final window
  std::optional<double> p_share_error_rated;            // mean spread of P_i / S_i in the final window
  std::optional<double> q_share_error;                  // same with Q_i / S_i
  std::optional<double> p_circulating_w;                // mean (sum |P_i| - |sum P_i|) / 2 in the final window
  std::optional<double> q_circulating_var;              // same with Q_i
  std::optional<double> v_dev_pu_max_after_connection;  // max |V - V*| / V* from all closed + settle
  std::optional<double> v_dev_pu_max_final;             // same in the final window
  Verdict verdict;
};

Metrics compute_metrics(const RunTables& t, const Scenario& s, const MetricParams& p, bool completed);

}  // namespace nmg::results
