#pragma once
// Faults a test plants inside a process, where no scenario fault reaches. The
// environment variable NMG_TEST_HOOKS, which every child inherits from
// `nmg run`, lists them separated by commas (docs/faults.md, "Test hooks"):
//
//   hang:<process>@<tick>            the process blocks forever inside its handler
//                                    of that tick: a wedged controller
//   lose_consensus:<process>@<tick>  the agent does not write its consensus sample
//                                    of that tick: a sample lost below the link model
//
// <process> as the scenario names it (agent3, relay2). Not scenario faults: what the
// run does about them goes by wall-clock timeouts, so it is not reproducible.
#include <stdexcept>
#include <string>
#include <vector>

#include "nmg/core/process_id.h"
#include "nmg/core/sim_time.h"

namespace nmg {

class TestHooks {
 public:
  enum class Kind { Hang, LoseConsensus };
  struct Hook {
    Kind kind;
    std::string process;
    Tick tick;
  };

  // Throws std::invalid_argument naming the entry that is not understood.
  static TestHooks parse(const std::string& text);
  // NMG_TEST_HOOKS, or none when it is unset.
  static TestHooks from_environment();

  bool has(Kind kind, ProcessId who, Tick k) const;
  const std::vector<Hook>& hooks() const { return hooks_; }

 private:
  std::vector<Hook> hooks_;
};

}  // namespace nmg
