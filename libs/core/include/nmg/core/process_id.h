#pragma once
// Who is who: every process has a role and a 1-based id within it.
#include <cstdint>
#include <string>

namespace nmg {

enum class Role : std::uint8_t { Launcher = 0, Plant = 1, Agent = 2, Relay = 3 };

struct ProcessId {
  Role role = Role::Launcher;
  std::uint16_t id = 0;

  friend bool operator==(const ProcessId&, const ProcessId&) = default;
  friend auto operator<=>(const ProcessId&, const ProcessId&) = default;
};

inline std::string role_name(Role r) {
  switch (r) {
    case Role::Launcher: return "launcher";
    case Role::Plant: return "plant";
    case Role::Agent: return "agent";
    case Role::Relay: return "relay";
  }
  return "unknown";
}

inline std::string to_string(ProcessId p) {
  return (p.role == Role::Plant || p.role == Role::Launcher) ? role_name(p.role)
                                                             : role_name(p.role) + std::to_string(p.id);
}

// Sets of IBR or breaker ids (1..64) as bit masks: the form the clock topic carries.
using IdMask = std::uint64_t;
inline constexpr int kMaxIds = 64;
constexpr IdMask id_bit(std::uint16_t id) { return IdMask{1} << (id - 1); }
constexpr bool mask_has(IdMask m, std::uint16_t id) { return (m & id_bit(id)) != 0; }

}  // namespace nmg
