#include "sweep_local.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <memory>
#include <thread>
#include <unistd.h>

#include "interrupt_flag.h"
#include "nmg/sweep/run_status.h"
#include "nmg/sweep/sweep_folder.h"
#include "supervisor.h"

namespace nmg::launcher {

namespace {

using SteadyClock = std::chrono::steady_clock;

struct Active {
  std::size_t index;  // into plan.runs
  std::unique_ptr<Supervisor> sup;  // one each: the run's own process group
  SteadyClock::time_point start;
};

// How long a run's `nmg run` gets between SIGTERM and SIGKILL: one over DDS stops its
// processes and cleans /dev/shm on SIGTERM; one in process does not look at it.
std::chrono::milliseconds kill_grace(const sweep::SweepPlan& plan) {
  return plan.mode == sweep::RunMode::Dds ? std::chrono::seconds(sweep::kKillGraceS) : std::chrono::milliseconds(200);
}

std::string duration_text(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

// "nmg sweep: 3/8 runs done, 1 failed, 2 running, about 1m20s left": rewritten in place on a
// terminal, a line per finished run otherwise (a log).
class SweepProgress {
 public:
  SweepProgress(std::size_t total, std::size_t already_done, int jobs)
      : total_(total), done_(already_done), jobs_(jobs), tty_(isatty(STDERR_FILENO) != 0) {}
  void finished(bool ok, double wall_s, std::size_t running) {
    running_ = running;
    ++done_;
    ++done_here_;
    failed_ += ok ? 0 : 1;
    wall_sum_ += wall_s;
    print(true);
  }
  void tick(std::size_t running) {
    running_ = running;
    if (tty_ && SteadyClock::now() - last_ > std::chrono::milliseconds(500)) print(false);
  }
  void end() {
    if (tty_ && printed_) std::fprintf(stderr, "\n");
  }

 private:
  void print(bool event) {
    if (!tty_ && !event) return;
    last_ = SteadyClock::now();
    std::string eta = "";
    if (done_here_ > 0 && done_ < total_) {
      const double per_run = wall_sum_ / static_cast<double>(done_here_);
      eta = ", about " + duration_text(per_run * static_cast<double>(total_ - done_) / jobs_) + " left";
    }
    std::fprintf(stderr, "%snmg sweep: %zu/%zu runs done, %zu failed, %zu running%s%s", tty_ ? "\r" : "", done_,
                 total_, failed_, running_, eta.c_str(), tty_ ? "   " : "\n");
    printed_ = true;
  }
  std::size_t total_, done_, done_here_ = 0, failed_ = 0, running_ = 0;
  int jobs_;
  bool tty_;
  bool printed_ = false;
  double wall_sum_ = 0;
  SteadyClock::time_point last_{};
};

}  // namespace

bool run_local(const std::string& dir, const sweep::SweepPlan& plan, const std::vector<std::size_t>& todo, int jobs,
               const std::string& nmg) {
  install_interrupt_handlers();
  std::deque<std::size_t> queue(todo.begin(), todo.end());
  std::vector<Active> active;
  SweepProgress progress(plan.runs.size(), plan.runs.size() - todo.size(), jobs);
  // Ends active[k]: its exit_status, the progress line, sweep.csv as it now stands.
  auto record = [&](std::size_t k, int code) {
    const Active& a = active[k];
    const double wall = std::chrono::duration<double>(SteadyClock::now() - a.start).count();
    const sweep::SweepRun& run = plan.runs[a.index];
    sweep::write_exit_status(sweep::run_dir(dir, run), {code, wall});
    active.erase(active.begin() + static_cast<std::ptrdiff_t>(k));
    const sweep::RunResult r = sweep::read_result(dir, plan, run);
    progress.finished(r.verdict && r.verdict->status == sweep::RunStatus::Ok, wall, active.size());
    sweep::write_sweep_csv(dir, plan, sweep::read_results(dir, plan));
  };
  while (!interrupted() && (!queue.empty() || !active.empty())) {
    while (!queue.empty() && static_cast<int>(active.size()) < jobs) {
      const std::size_t i = queue.front();
      queue.pop_front();
      const std::string folder = sweep::run_dir(dir, plan.runs[i]);
      sweep::clear_exit_status(folder);
      auto sup = std::make_unique<Supervisor>();
      sup->spawn({Role::Launcher, static_cast<std::uint16_t>(i % 65536)}, sweep::run_arguments(nmg, folder, plan),
                 folder + "/nmg_run.out");
      active.push_back({i, std::move(sup), SteadyClock::now()});
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (std::size_t k = 0; k < active.size();) {
      const auto exits = active[k].sup->reap();
      if (!exits.empty()) {
        const ChildExit& e = exits.front();
        record(k, e.signaled ? 128 + e.signal : e.exit_code);  // as a shell reports a signal
      } else if (std::chrono::duration<double>(SteadyClock::now() - active[k].start).count() > plan.timeout_s) {
        active[k].sup->terminate_all(kill_grace(plan));
        record(k, sweep::kTimedOutCode);
      } else {
        ++k;
      }
    }
    progress.tick(active.size());
  }
  // Interrupted: the running runs get no result, so that the next invocation runs them again.
  for (auto& a : active) a.sup->terminate_all(kill_grace(plan));
  progress.end();
  return !interrupted();
}

}  // namespace nmg::launcher
