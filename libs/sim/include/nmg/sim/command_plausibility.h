#pragma once
// A command the plant must not integrate: a reference no working controller
// sends (scenario plant.command_limits). Checked before a command reaches the
// model; the IBR then holds its last references, as for a lost command.
#include <optional>
#include <string>

#include "nmg/scenario/scenario.h"
#include "nmg/sim/sample_data.h"

namespace nmg::sim {

// Why the command is refused, or nothing if it may be applied.
std::optional<std::string> implausible(const CommandData& c, const CommandLimits& limits);

}  // namespace nmg::sim
