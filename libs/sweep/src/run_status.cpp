#include "nmg/sweep/run_status.h"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

namespace nmg::sweep {

std::string to_string(RunStatus s) {
  switch (s) {
    case RunStatus::Ok: return "ok";
    case RunStatus::Failed: return "failed";
    case RunStatus::Timeout: return "timeout";
  }
  return "?";
}

std::string exit_status_text(const ExitStatus& e) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d %.3f\n", e.code, e.wall_time_s);
  return buf;
}

std::optional<ExitStatus> parse_exit_status(const std::string& text) {
  std::istringstream in(text);
  ExitStatus e;
  if (!(in >> e.code >> e.wall_time_s)) return std::nullopt;
  std::string rest;
  if (in >> rest) return std::nullopt;
  return e;
}

namespace {

// The last line of `output` that starts with `prefix`, without it; empty if none.
std::string last_line_after(const std::string& output, const std::string& prefix) {
  std::istringstream in(output);
  std::string found;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) == 0) found = line.substr(prefix.size());
  }
  return found;
}

std::string last_nonempty_line(const std::string& output) {
  std::istringstream in(output);
  std::string found;
  for (std::string line; std::getline(in, line);) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) found = line;
  }
  return found;
}

}  // namespace

RunVerdict run_verdict(const ExitStatus& e, const std::optional<nlohmann::json>& summary, const std::string& output,
                       double timeout_s) {
  char limit[64];
  std::snprintf(limit, sizeof limit, "%g", timeout_s);
  if (e.code == kTimedOutCode) return {RunStatus::Timeout, std::string("killed after the timeout of ") + limit + " s"};
  if (e.code == 0) {
    if (summary && summary->value("completed", false)) return {RunStatus::Ok, ""};
    return {RunStatus::Failed, summary ? "summary.json says the run did not complete" : "exit 0 but no summary.json"};
  }
  if (e.code == 2) {
    const std::string why = last_line_after(output, "nmg: bad input: ");
    return {RunStatus::Failed, "bad input: " + (why.empty() ? last_nonempty_line(output) : why)};
  }
  if (e.code > 128 && e.code < 128 + 65) {
    const int sig = e.code - 128;
    return {RunStatus::Failed, "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")"};
  }
  if (summary && summary->contains("incomplete_reason") && (*summary)["incomplete_reason"].is_string())
    return {RunStatus::Failed, "incomplete: " + (*summary)["incomplete_reason"].get<std::string>()};
  const std::string error = last_line_after(output, "nmg: error: ");
  if (!error.empty()) return {RunStatus::Failed, "error: " + error};
  const std::string last = last_nonempty_line(output);
  return {RunStatus::Failed, "exit code " + std::to_string(e.code) + (last.empty() ? "" : ": " + last)};
}

}  // namespace nmg::sweep
