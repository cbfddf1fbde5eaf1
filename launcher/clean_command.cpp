#include "clean_command.h"

#include <cstdio>

#include "test_hosts.h"

namespace nmg::launcher {

int clean_command(const CleanOptions& opt) {
  if (const std::string missing = missing_privileges(false); !missing.empty()) {
    std::fprintf(stderr, "nmg clean: %s\n", missing.c_str());
    return 2;
  }
  const auto removed = remove_left_behind(opt.domain_id);
  for (const auto& name : removed) std::printf("removed %s\n", name.c_str());
  std::printf("nmg clean: %zu test-host object(s) removed\n", removed.size());
  return 0;
}

}  // namespace nmg::launcher
