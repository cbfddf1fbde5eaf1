// Spellings shared by the JSON writer and reader (docs/network_json.md).
#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "nmg/emt/transformer.hpp"
#include "nmg/feeder/circuit_description.hpp"

namespace nmg::feeder::json_names {

inline constexpr std::string_view kFormat = "nmg-network";
inline constexpr std::string_view kGround = "ground";

inline constexpr std::array<std::pair<emt::WindingConnection, std::string_view>, 3> kConnections{{
    {emt::WindingConnection::wye, "wye"},
    {emt::WindingConnection::delta_ab, "delta_ab"},
    {emt::WindingConnection::delta_ac, "delta_ac"},
}};

inline constexpr std::array<std::pair<ShuntKind, std::string_view>, 2> kShuntKinds{{
    {ShuntKind::load, "load"},
    {ShuntKind::capacitor, "capacitor"},
}};

}  // namespace nmg::feeder::json_names
