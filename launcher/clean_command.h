#pragma once
// `nmg clean`: removes what killed runs left on this machine.
#include <optional>

namespace nmg::launcher {

struct CleanOptions {
  std::optional<int> domain_id;  // only this domain's (even if its lock is held)
};

// Removes the test hosts (docs/deployment.md) of every run that is gone and
// prints their names. Exit code 0, or 2 without the privileges to.
int clean_command(const CleanOptions& opt);

}  // namespace nmg::launcher
