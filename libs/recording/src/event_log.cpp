#include "nmg/recording/event_log.h"

#include <chrono>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace nmg::recording {

std::int64_t wall_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

EventLog::EventLog(const std::string& path, std::string source, std::int64_t run_epoch_ns, ControlClock clock,
                   bool append)
    : file_(std::fopen(path.c_str(), append ? "a" : "w")), source_(std::move(source)), run_epoch_ns_(run_epoch_ns), clock_(clock) {
  if (!file_) throw std::runtime_error("cannot write events file " + path);
}

EventLog::~EventLog() {
  if (file_) std::fclose(file_);
}

void EventLog::log(Tick tick, const std::string& kind, const std::string& detail) {
  if (!file_) return;
  nlohmann::json j;
  j["tick"] = tick;
  j["sim_time_s"] = clock_.seconds_of(tick);
  j["wall_time_s"] = static_cast<double>(wall_clock_ns() - run_epoch_ns_) * 1e-9;
  j["source"] = source_;
  j["kind"] = kind;
  j["detail"] = detail;
  std::fputs((j.dump() + "\n").c_str(), file_);
  std::fflush(file_);
}

void EventLog::flush() {
  if (file_) std::fflush(file_);
}

}  // namespace nmg::recording
