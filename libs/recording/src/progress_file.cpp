#include "nmg/recording/progress_file.h"

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

namespace nmg::recording {

std::optional<Progress> read_progress(const std::string& out_dir) {
  std::ifstream in(out_dir + "/progress.json");
  if (!in) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(in);
    return Progress{j.at("tick"), j.at("last_tick"), j.at("sim_time_s"), j.at("wall_time_s")};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void write_progress(const std::string& out_dir, const Progress& p) {
  const std::string tmp = out_dir + "/.progress.json.tmp";
  {
    std::ofstream out(tmp);
    out << nlohmann::json{{"tick", p.tick}, {"last_tick", p.last_tick}, {"sim_time_s", p.sim_time_s},
                          {"wall_time_s", p.wall_time_s}}
               .dump()
        << "\n";
  }
  std::rename(tmp.c_str(), (out_dir + "/progress.json").c_str());
}

}  // namespace nmg::recording
