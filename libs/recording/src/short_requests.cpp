#include "nmg/recording/short_requests.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace nmg::recording {

namespace fs = std::filesystem;

std::string short_requests_dir(const std::string& out_dir) { return out_dir + "/short_requests"; }

std::string write_short_request(const std::string& out_dir, const OnDemandShort& r) {
  const std::string dir = short_requests_dir(out_dir);
  fs::create_directories(dir);
  nlohmann::json j{{"bus", r.fault.bus},
                   {"phases", phases_text(r.fault)},
                   {"r_ohm", r.fault.r_ohm},
                   {"r_ground_ohm", r.fault.r_ground_ohm}};
  if (r.duration_ns) j["duration_ns"] = *r.duration_ns;
  // Names sort in the order written: wall-clock nanoseconds, then the writer's pid.
  const auto now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::system_clock::now().time_since_epoch()).count();
  char name[64];
  std::snprintf(name, sizeof name, "short-%020lld-%d.json", static_cast<long long>(now_ns), static_cast<int>(getpid()));
  const std::string path = dir + "/" + name;
  const std::string tmp = dir + "/." + name + ".tmp";  // the taker skips dot files
  std::ofstream(tmp) << j.dump() << "\n";
  fs::rename(tmp, path);
  return path;
}

std::vector<OnDemandShort> take_short_requests(const std::string& out_dir) {
  std::vector<OnDemandShort> out;
  std::error_code ec;
  const std::string dir = short_requests_dir(out_dir);
  if (!fs::is_directory(dir, ec)) return out;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind("short-", 0) == 0) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    try {
      std::ifstream in(f);
      const nlohmann::json j = nlohmann::json::parse(in);
      OnDemandShort r;
      r.fault.bus = j.at("bus").get<std::string>();
      if (!parse_phases(j.at("phases").get<std::string>(), r.fault).empty()) throw std::invalid_argument("phases");
      r.fault.r_ohm = j.at("r_ohm").get<double>();
      r.fault.r_ground_ohm = j.at("r_ground_ohm").get<double>();
      if (j.contains("duration_ns")) r.duration_ns = j.at("duration_ns").get<SimTimeNs>();
      out.push_back(r);
    } catch (const std::exception&) {
      // not a request of ours: dropped below all the same
    }
    fs::remove(f, ec);
  }
  return out;
}

}  // namespace nmg::recording
