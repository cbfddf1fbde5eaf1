#pragma once
// Reading an input file named on the command line or in another input file.
// Every way the path can be wrong (missing, a folder, a device or pipe, no
// permission, a read error) is an InputError naming the path and the problem,
// never a stream's own exception or an empty text: a folder opens as a stream
// on Linux and fails only at the first read, and a pipe would block the open.
#include <string>

namespace nmg {

// The whole file. `field` names what the path was given as (e.g. "--taps", "extends").
std::string read_input_file(const std::string& path, const std::string& field = "(file)");

// The same checks without reading: `path` is a regular file this process may read.
void check_input_file(const std::string& path, const std::string& field = "(file)");

// `path` is a folder (e.g. a run's output folder given as DIR).
void check_input_folder(const std::string& path, const std::string& field = "DIR");

}  // namespace nmg
