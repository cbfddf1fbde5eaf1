#include "nmg_process.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "nmg/recording/progress_file.h"
#include "nmg/dds/shm_cleanup.h"

namespace nmg::test {

namespace fs = std::filesystem;

namespace {
std::string test_root() {
  const char* t = std::getenv("TMPDIR");
  return std::string(t ? t : "/tmp") + "/nmg-tests-" + std::to_string(getpid());
}

constexpr const char* kKeptMarker = "KEPT";

// A folder of a test process that is gone: killed before its teardown (a ctest
// timeout, a signal), so nobody else will remove it.
bool orphaned_test_root(const fs::path& dir) {
  const std::string name = dir.filename().string(), prefix = "nmg-tests-";
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size() || name.size() > prefix.size() + 9) return false;
  const std::string digits = name.substr(prefix.size());
  if (!std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c) != 0; })) return false;
  const pid_t pid = static_cast<pid_t>(std::stol(digits));
  if (pid == getpid() || kill(pid, 0) == 0 || errno != ESRCH) return false;
  std::error_code ec;
  return !fs::exists(dir / kKeptMarker, ec);
}

// Every run folder of this test process lives under test_root(); it goes when
// the tests end, passed or failed. NMG_KEEP_TEST_DIRS=1 keeps it to look at.
// At the start, the folders of test processes killed before their end go.
class TestRootCleanup : public ::testing::Environment {
 public:
  void SetUp() override {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fs::path(test_root()).parent_path(), ec)) {
      if (orphaned_test_root(e.path())) fs::remove_all(e.path(), ec);
    }
  }
  void TearDown() override {
    if (std::getenv("NMG_KEEP_TEST_DIRS")) {
      std::ofstream(test_root() + "/" + kKeptMarker) << "NMG_KEEP_TEST_DIRS\n";
      std::fprintf(stderr, "kept %s (NMG_KEEP_TEST_DIRS)\n", test_root().c_str());
      return;
    }
    std::error_code ec;
    fs::remove_all(test_root(), ec);
  }
};
[[maybe_unused]] const ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new TestRootCleanup);
}  // namespace

NmgProcess::NmgProcess(const std::vector<std::string>& args) {
  static int counter = 0;
  fs::create_directories(test_root());
  stderr_path_ = test_root() + "/nmg-stderr-" + std::to_string(++counter) + ".txt";
  std::vector<std::string> argv{std::string(NMG_BIN_DIR) + "/nmg"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    setpgid(0, 0);  // its own group; its children die with it (PR_SET_PDEATHSIG)
    const int fd = open(stderr_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDERR_FILENO);
    dup2(fd, STDOUT_FILENO);
    execv(cargv[0], cargv.data());
    _exit(127);
  }
  setpgid(pid_, pid_);
}

NmgProcess::~NmgProcess() {
  if (!reaped_) {
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

Finished NmgProcess::wait(std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  Finished f;
  while (true) {
    if (waitpid(pid_, &status, WNOHANG) == pid_) break;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(-pid_, SIGKILL);
      waitpid(pid_, &status, 0);
      reaped_ = true;
      f.stderr_text = read_text(stderr_path_);
      return f;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  reaped_ = true;
  f.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  f.stderr_text = read_text(stderr_path_);
  return f;
}

ScopedHooks::ScopedHooks(const std::string& hooks) { setenv("NMG_TEST_HOOKS", hooks.c_str(), 1); }
ScopedHooks::~ScopedHooks() { unsetenv("NMG_TEST_HOOKS"); }

Finished run_nmg(const std::vector<std::string>& args, std::chrono::seconds timeout) {
  NmgProcess p(args);
  return p.wait(timeout);
}

std::string fresh_dir(const std::string& name) {
  const std::string dir = test_root() + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string source_path(const std::string& relative) { return std::string(NMG_SOURCE_DIR) + "/" + relative; }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("missing " + path);
  return nlohmann::json::parse(in);
}

std::vector<std::string> csv_rows(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line)) rows.push_back(line);
  return rows;
}

std::string scenario_variant(const std::string& path, const std::string& name, const std::string& from,
                             const std::string& to) {
  std::string text = read_text(path);
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("'" + from + "' not in " + path);
  text.replace(at, from.size(), to);
  fs::create_directories(test_root());
  const std::string out = test_root() + "/" + name;
  std::ofstream(out) << text;
  return out;
}

std::string first_difference(const std::string& path_a, const std::string& path_b, std::size_t lines) {
  auto a = csv_rows(path_a), b = csv_rows(path_b);
  a.resize(std::min(a.size(), lines));
  b.resize(std::min(b.size(), lines));
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i] != b[i]) return "line " + std::to_string(i + 1) + ": " + a[i].substr(0, 120) + " | " + b[i].substr(0, 120);
  }
  if (a.size() != b.size()) return std::to_string(a.size()) + " lines against " + std::to_string(b.size());
  return "";
}

std::string scenario_extending(const std::string& base, const std::string& name, const std::string& overrides) {
  fs::create_directories(test_root());
  const std::string out = test_root() + "/" + name;
  std::ofstream(out) << "extends: " << fs::absolute(base).string() << "\n" << overrides << "\n";
  return out;
}

bool wait_for_tick(const std::string& out_dir, long tick, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (auto p = recording::read_progress(out_dir); p && p->tick >= tick) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

int domain_of_running(const std::string& out_dir) { return read_json(out_dir + "/processes.json")["domain_id"]; }

pid_t pid_of(const std::string& out_dir, const std::string& name) {
  return read_json(out_dir + "/processes.json")[name].get<pid_t>();
}

std::vector<pid_t> child_pids(const std::string& out_dir) {
  std::vector<pid_t> pids;
  const nlohmann::json table = read_json(out_dir + "/processes.json");
  for (const auto& [name, pid] : table.items()) {
    if (name != "launcher" && name != "domain_id" && name != "plan") pids.push_back(pid.get<pid_t>());
  }
  return pids;
}

bool alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return false;
  std::string pid_field, comm, state;
  stat >> pid_field >> comm >> state;
  return state != "Z";  // a zombie has exited; only its parent's reaping is left
}

std::set<std::string> shm_files_of(const std::vector<pid_t>& pids) {
  std::set<std::string> files;
  for (pid_t pid : pids) {
    std::ifstream maps("/proc/" + std::to_string(pid) + "/maps");
    std::string line;
    while (std::getline(maps, line)) {
      const auto at = line.find("/dev/shm/");
      if (at != std::string::npos) files.insert(line.substr(at + 9, line.find(' ', at) - at - 9));
    }
  }
  return files;
}

std::vector<std::string> left_behind(const std::set<std::string>& files, int domain_id) {
  const auto used = dds::shm_paths_in_use("/dev/shm");
  std::vector<std::string> left;
  for (const auto& name : files) {
    if (fs::exists("/dev/shm/" + name)) left.push_back(name);
  }
  for (const auto& e : fs::directory_iterator("/dev/shm")) {
    const std::string name = e.path().filename().string();
    if (dds::is_domain_port_file(name, domain_id) && !used.count(name)) left.push_back(name);
  }
  return left;
}

std::vector<EventRow> event_rows(const std::string& out) {
  std::vector<EventRow> rows;
  for (const std::string& row : csv_rows(out + "/events.csv")) {
    std::vector<std::string> f;
    std::stringstream line(row);
    for (std::string cell; std::getline(line, cell, ',');) f.push_back(cell);
    if (f.size() < 5 || f[0] == "sim_time_s") continue;
    rows.push_back({std::stod(f[0]), f[3], f[4], f.size() > 5 ? f[5] : "", std::stod(f[2])});
  }
  return rows;
}

double first_event(const std::vector<EventRow>& rows, const std::string& source, const std::string& kind,
                   const std::string& detail, double from_s) {
  for (const EventRow& e : rows) {
    if (e.t_s >= from_s && e.source == source && e.kind == kind && e.detail.rfind(detail, 0) == 0) return e.t_s;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace nmg::test
