#pragma once
// Runs an external program (gnuplot) without a shell: fork, chdir, exec.
#include <string>
#include <vector>

namespace nmg::results {

struct ProgramResult {
  bool started = false;  // false: the program could not be executed (see output)
  int exit_code = -1;    // -1 if it did not exit normally
  std::string output;    // its stdout and stderr together
  bool ok() const { return started && exit_code == 0; }
};

// argv[0] is the program's path; the child runs in work_dir with stdin from
// /dev/null. Blocks until it ends.
ProgramResult run_program(const std::vector<std::string>& argv, const std::string& work_dir);

}  // namespace nmg::results
