#pragma once
// The intruder program (intruder.cpp) as a child of a test, and waiting for a
// run's domain id: for the "Who may write" and "Secure runs" tests.
#include <chrono>
#include <string>
#include <sys/types.h>
#include <vector>

namespace nmg::test {

class Intruder {
 public:
  // Starts `intruder DOMAIN args...`, its output into out_path.
  Intruder(int domain, const std::vector<std::string>& args, const std::string& out_path);
  ~Intruder() { stop(); }
  Intruder(const Intruder&) = delete;
  Intruder& operator=(const Intruder&) = delete;
  // Ends it (SIGTERM, then SIGKILL) and returns its output ("wrote N matched W read R").
  std::string stop();

 private:
  std::string out_path_;
  pid_t pid_ = -1;
};

// What the intruder printed: samples written, readers and writers matched.
struct IntruderReport {
  long wrote = -1, matched = -1, read = -1;
};
IntruderReport parse_intruder_report(const std::string& text);

// The run's domain id, once the launcher has written its process table whole; -1 at the timeout.
int wait_for_domain(const std::string& out, std::chrono::seconds timeout);

}  // namespace nmg::test
