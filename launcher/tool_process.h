#pragma once
// Running a short system tool (ip, nft) to completion from the launcher, which
// has DDS threads, signal handlers and children of its own: the tool gets its
// own process group (a Ctrl-C at the terminal reaches the launcher, which then
// tears down, not the tool doing the teardown), default signal dispositions,
// its input and output in memory files (no pipe to block on or break), and a
// deadline after which it is killed.
#include <chrono>
#include <string>
#include <vector>

namespace nmg::launcher {

struct ToolResult {
  int exit_code = -1;  // -1: killed by a signal, timed out or not started
  std::string output;  // stdout and stderr
};

// How long an ip or nft call may take: they finish in milliseconds; a wedged
// one must not stall the supervision loop or the teardown for longer.
inline constexpr std::chrono::seconds kToolDeadline{10};

// Runs argv (argv[0] found on the PATH) with `input` on its stdin and waits for
// it, at most `deadline`. Never throws.
ToolResult run_tool(const std::vector<std::string>& argv, const std::string& input,
                    std::chrono::milliseconds deadline = kToolDeadline);

}  // namespace nmg::launcher
