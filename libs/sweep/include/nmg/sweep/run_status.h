#pragma once
// How a run ended, from what it left in its folder: the exit status the
// backend recorded (exit_status: "<code> <wall seconds>", the code as a shell
// reports it: 124 timed out as timeout(1) says, 128 + N killed by signal N),
// summary.json if `nmg run` wrote one, and the tail of its output. The local
// backend and a Slurm task write the same file, so one reading serves both. Pure.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace nmg::sweep {

enum class RunStatus { Ok, Failed, Timeout };
std::string to_string(RunStatus s);

struct ExitStatus {
  int code = 0;
  double wall_time_s = 0;
};

// timeout(1)'s code for a command it had to stop; the local backend uses it too.
inline constexpr int kTimedOutCode = 124;
// Between SIGTERM and SIGKILL for a run past its timeout, in both backends: long enough for an
// `nmg run` over DDS to stop its processes and remove its shared-memory files.
inline constexpr int kKillGraceS = 10;

std::string exit_status_text(const ExitStatus& e);
// Empty for text that is not "<code> <seconds>".
std::optional<ExitStatus> parse_exit_status(const std::string& text);

struct RunVerdict {
  RunStatus status = RunStatus::Failed;
  std::string reason;  // empty when ok
};

// `output` is what `nmg run` printed (its last lines are enough); `timeout_s` goes into the reason.
RunVerdict run_verdict(const ExitStatus& e, const std::optional<nlohmann::json>& summary, const std::string& output,
                       double timeout_s);

}  // namespace nmg::sweep
