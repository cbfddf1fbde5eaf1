// Reads an OpenDSS feeder (the subset documented in docs/network.md) into the network model.
#pragma once

#include "nmg/network/dss_error.hpp"
#include "nmg/network/network.hpp"

#include <filesystem>
#include <string>

namespace nmg::network {

// Reads `path` and every file it redirects to. Throws DssError on any unsupported or malformed
// input; nothing is skipped silently.
Network read_opendss(const std::filesystem::path& path);

// Same, from text in memory; `virtual_path` names it in errors and anchors relative redirects.
Network read_opendss_text(const std::string& text, const std::filesystem::path& virtual_path);

}  // namespace nmg::network
