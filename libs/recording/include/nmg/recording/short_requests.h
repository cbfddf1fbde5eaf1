#pragma once
// On-demand shorts in transit from `nmg fault DIR short` to the running plant: one small
// JSON file per request in DIR/short_requests/, written by atomic rename and taken (read and
// removed) by the plant before each tick's advance, in the order they were written. The
// plant reads the same run folder it writes into, over DDS or in-process alike.
#include <string>
#include <vector>

#include "nmg/scenario/on_demand_short.h"

namespace nmg::recording {

std::string short_requests_dir(const std::string& out_dir);
// Returns the request file's path.
std::string write_short_request(const std::string& out_dir, const OnDemandShort& r);
// Every pending request, oldest first; each file is removed. A file that does not read
// (not from this command) is removed and skipped.
std::vector<OnDemandShort> take_short_requests(const std::string& out_dir);

}  // namespace nmg::recording
