// Every command's file and folder arguments, given the wrong kind of path: a
// folder for a file, a missing path, a file that cannot be read, a file for a
// folder. Each is bad input: exit 2, the path and the problem in the message,
// never a C++ library's exception text and never a hang.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "nmg_process.h"

namespace nmg::test {
namespace {

namespace fs = std::filesystem;

// What a wrong path is, and words one of which the message must hold.
struct WrongPath {
  std::string name;
  std::function<std::string(const std::string& dir)> make;
  std::vector<std::string> problem_words;
};

// Root reads a mode-000 file: /proc/self/mem opens for everyone and fails at the first read.
const std::string kUnreadable = "/proc/self/mem";

std::vector<WrongPath> wrong_files() {
  return {
      {"folder", [](const std::string& dir) { return dir; }, {"folder", "directory"}},
      {"missing", [](const std::string& dir) { return dir + "/none.yaml"; }, {"not exist", "missing"}},
      {"unreadable", [](const std::string&) { return kUnreadable; }, {"cannot be read", "Input/output error"}},
  };
}

std::vector<WrongPath> wrong_folders() {
  return {
      {"file", [](const std::string& dir) {
         const std::string f = dir + "/a_file";
         std::ofstream(f) << "x\n";
         return f;
       }, {"not a folder", "is not a folder", "not the folder", "no run"}},
      {"missing", [](const std::string& dir) { return dir + "/none"; }, {"not exist", "not a folder", "no run"}},
  };
}

// A command line with the path put in for PATH.
struct Command {
  std::string name;
  std::vector<std::string> args;
};

std::vector<Command> file_commands(const std::string& out) {
  return {
      {"validate", {"validate", "PATH"}},
      {"validate_plan", {"validate", "PATH", "--plan"}},
      {"run", {"run", "PATH", "--out", out + "/run"}},
      {"run_in_process", {"run", "PATH", "--out", out + "/run", "--in-process"}},
      {"served_load", {"served-load", "PATH"}},
      {"bench_lockstep", {"bench-lockstep", "PATH", "--work-dir", out + "/bench"}},
      {"powerflow", {"powerflow", "PATH", "--out", out + "/v.csv"}},
      {"faultstudy", {"faultstudy", "PATH", "--out", out + "/f.csv"}},
      {"export_network", {"export-network", "PATH", "--out", out + "/n.json"}},
      {"sweep", {"sweep", "PATH", "--out", out + "/sweep"}},
      {"params_update_docs", {"params", "--update-docs", "PATH"}},
      {"plan", {"plan", "PATH", "--hosts", out + "/none.yaml", "--domain", "5"}},
      {"plan_hosts", {"plan", source_path("configs/standin_7mg.yaml"), "--hosts", "PATH", "--domain", "5"}},
      {"node", {"node", "agent", "1", "--scenario", "PATH", "--domain", "5", "--out", out + "/node"}},
  };
}

std::vector<Command> folder_commands() {
  return {
      {"report", {"report", "PATH"}},
      {"fault", {"fault", "PATH", "kill", "agent1"}},
      {"sweep_collect", {"sweep", "--collect", "PATH"}},
  };
}

void expect_bad_path(const std::vector<std::string>& args, const std::string& path, const WrongPath& wrong) {
  const Finished f = run_nmg(args, std::chrono::seconds(30));
  std::string line;
  for (const auto& a : args) line += a + " ";
  EXPECT_EQ(f.exit_code, 2) << line << "\n" << f.stderr_text;
  EXPECT_NE(f.stderr_text.find(path), std::string::npos) << line << ": the path is not named\n" << f.stderr_text;
  const bool says_why = std::any_of(wrong.problem_words.begin(), wrong.problem_words.end(),
                                    [&](const std::string& w) { return f.stderr_text.find(w) != std::string::npos; });
  EXPECT_TRUE(says_why) << line << ": the problem is not said\n" << f.stderr_text;
  for (const char* library_text : {"basic_filebuf", "basic_ios", "terminate called", "what():"}) {
    EXPECT_EQ(f.stderr_text.find(library_text), std::string::npos) << line << "\n" << f.stderr_text;
  }
}

std::vector<std::string> with_path(std::vector<std::string> args, const std::string& path) {
  for (auto& a : args) {
    if (a == "PATH") a = path;
  }
  return args;
}

TEST(FileArguments, EveryCommandRejectsAFolderAMissingOrAnUnreadableFileWithExit2) {
  const std::string dir = fresh_dir("file_arguments");
  for (const auto& wrong : wrong_files()) {
    const std::string path = wrong.make(dir);
    for (const auto& c : file_commands(dir)) {
      SCOPED_TRACE(c.name + " with a " + wrong.name + " path");
      expect_bad_path(with_path(c.args, path), path, wrong);
    }
  }
}

TEST(FileArguments, EveryFolderArgumentRejectsAFileOrAMissingFolderWithExit2) {
  const std::string dir = fresh_dir("folder_arguments");
  for (const auto& wrong : wrong_folders()) {
    const std::string path = wrong.make(dir);
    for (const auto& c : folder_commands()) {
      SCOPED_TRACE(c.name + " with a " + wrong.name + " path");
      expect_bad_path(with_path(c.args, path), path, wrong);
    }
  }
}

// An output file that is a folder is a mistake of the same kind.
TEST(FileArguments, AnOutputFileThatIsAFolderIsBadInput) {
  const std::string dir = fresh_dir("output_folder");
  const std::string feeder = source_path("configs/ieee13/IEEE13Nodeckt.dss");
  for (const std::string cmd : {"powerflow", "faultstudy", "export-network"}) {
    SCOPED_TRACE(cmd);
    expect_bad_path({cmd, feeder, "--out", dir}, dir, {"folder", nullptr, {"folder"}});
  }
  const std::string a_file = dir + "/a_file";
  std::ofstream(a_file) << "x\n";
  expect_bad_path({"run", source_path("configs/standin_7mg.yaml"), "--out", a_file, "--in-process"}, a_file,
                  {"file", nullptr, {"cannot create", "not a folder"}});
}

}  // namespace
}  // namespace nmg::test
