#pragma once
// Runs one step function on behalf of several threads, one at a time, and never
// makes a poking thread wait: a thread that finds the step busy leaves its
// poke to the running one, which steps again before it lets go. So every poke
// is followed by a whole step that starts after it. The owner's thread may
// lock mutex() to exclude the step (blocking); it must poke after unlocking,
// since pokes that came while it held the lock were left to it.
//
// Why: DDS receive threads call back with their reader's lock held. A callback
// that blocked on a lock whose holder takes from that reader would deadlock;
// try-lock plus the pending flag never blocks.
#include <atomic>
#include <functional>
#include <mutex>
#include <utility>

namespace nmg {

class CoalescingRunner {
 public:
  explicit CoalescingRunner(std::function<void()> step) : step_(std::move(step)) {}

  void poke() {
    pending_.store(true);
    // Someone must see pending_ after the last store: whoever holds the lock
    // re-checks it after each step, and re-checks once more after unlocking.
    while (pending_.load()) {
      std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
      if (!lock.owns_lock()) return;  // the holder steps again for us
      while (pending_.exchange(false)) step_();
    }
  }

  std::mutex& mutex() { return mutex_; }

 private:
  std::function<void()> step_;
  std::mutex mutex_;
  std::atomic<bool> pending_{false};
};

}  // namespace nmg
