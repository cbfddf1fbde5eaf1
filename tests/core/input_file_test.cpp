// Every way an input path can be wrong is an InputError naming the path and the problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

#include "nmg/core/input_error.h"
#include "nmg/core/input_file.h"

namespace nmg {
namespace {

namespace fs = std::filesystem;

class InputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("nmg-input-file-" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string problem_of(const std::string& path) {
    try {
      (void)read_input_file(path, "scenario");
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.field(), "scenario");
      return e.problem();
    }
    return "(read)";
  }
  fs::path dir_;
};

TEST_F(InputFile, ReadsAWholeFile) {
  std::ofstream(dir_ / "a.yaml") << "name: x\n";
  EXPECT_EQ(read_input_file((dir_ / "a.yaml").string()), "name: x\n");
}

TEST_F(InputFile, AFolderAMissingFileAndAPipeAreEachNamed) {
  EXPECT_EQ(problem_of(dir_.string()), "is a folder, not a file");
  EXPECT_EQ(problem_of((dir_ / "none.yaml").string()), "does not exist");
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(problem_of(fifo).find("not a regular file"), std::string::npos);  // and no open that blocks
}

// Root reads a mode-000 file; /proc/self/mem opens and fails at the first read for everyone.
TEST_F(InputFile, AFileThatCannotBeReadSaysWhy) {
  EXPECT_NE(problem_of("/proc/self/mem").find("cannot be read"), std::string::npos);
  if (geteuid() != 0) {
    std::ofstream(dir_ / "secret.yaml") << "x";
    fs::permissions(dir_ / "secret.yaml", fs::perms::none);
    EXPECT_NE(problem_of((dir_ / "secret.yaml").string()).find("Permission denied"), std::string::npos);
  }
}

TEST_F(InputFile, FolderChecks) {
  EXPECT_NO_THROW(check_input_folder(dir_.string()));
  std::ofstream(dir_ / "f") << "x";
  EXPECT_THROW(check_input_folder((dir_ / "f").string()), InputError);
  EXPECT_THROW(check_input_file(dir_.string()), InputError);
  EXPECT_NO_THROW(check_input_file((dir_ / "f").string()));
}

}  // namespace
}  // namespace nmg
