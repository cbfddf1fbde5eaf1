#pragma once
// Numbers as text, one format per use.
#include <string>

namespace nmg::results {

std::string round_trip_number(double v);  // %.17g: the double exactly, as the recorders print it
std::string short_number(double v);       // %.6g: for messages and the report
std::string time_text(double time_s);     // %.6f: time_s as the recorders print it

}  // namespace nmg::results
