#pragma once
// Wakes a waiting thread once a number of samples has arrived on the readers
// it listens to, rather than at every sample: a wait set woke the plant at
// most of the 13 answers of a tick, each wake-up a context switch on 2 cores.
// Counting is a hint, not the barrier: the waiter takes and checks what came,
// then waits for what is still missing, with a timeout for its housekeeping.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

namespace nmg::dds {

class ArrivalSignal : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // From the DDS receive threads; holds no lock but this one's, briefly.
  void on_data_available(eprosima::fastdds::dds::DataReader*) override {
    if (arrived_.fetch_add(1) + 1 < target_.load()) return;
    std::lock_guard<std::mutex> lock(mutex_);
    woken_.notify_one();
  }

  // Samples arrived so far. Read it before taking them: every later arrival
  // is then either taken or counted towards the next target.
  std::uint64_t arrived() const { return arrived_.load(); }

  // Waits until arrived() >= target, or the deadline.
  void wait_until(std::uint64_t target, std::chrono::steady_clock::time_point deadline) {
    target_.store(target);
    std::unique_lock<std::mutex> lock(mutex_);
    woken_.wait_until(lock, deadline, [&] { return arrived_.load() >= target; });
  }

 private:
  std::atomic<std::uint64_t> arrived_{0};
  std::atomic<std::uint64_t> target_{0};
  std::mutex mutex_;
  std::condition_variable woken_;
};

}  // namespace nmg::dds
