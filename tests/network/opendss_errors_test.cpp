// Every input the reader cannot honour is a DssError naming file, line, element and property.
#include "nmg/network/opendss_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include <unistd.h>

namespace nmg::network {
namespace {

const std::string kSource = "New Circuit.t basekv=4.16 bus1=src\n";

// Reads `text` (as file "bad.dss") and returns the error it must raise.
DssError error_of(const std::string& text) {
  try {
    read_opendss_text(text, "bad.dss");
  } catch (const DssError& e) {
    return e;
  }
  ADD_FAILURE() << "no DssError for:\n" << text;
  return DssError({}, "", "", "");
}

void expect_error(const std::string& text, int line, const std::string& element, const std::string& property,
                  const std::string& problem_part) {
  const DssError e = error_of(text);
  EXPECT_EQ(e.where().file, "bad.dss");
  EXPECT_EQ(e.where().line, line) << e.what();
  EXPECT_EQ(e.element(), element) << e.what();
  EXPECT_EQ(e.property(), property) << e.what();
  EXPECT_NE(std::string(e.what()).find(problem_part), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("bad.dss:" + std::to_string(line)), std::string::npos) << e.what();
}

TEST(OpenDssErrors, UnsupportedElementClassIsAnError) {
  expect_error(kSource + "New Fuse.f1 MonitoredObj=Line.l\n", 2, "fuse.f1", "", "class 'fuse' not supported");
}

TEST(OpenDssErrors, UnsupportedPropertyIsAnError) {
  expect_error(kSource + "New Load.l1 bus1=src.1 phases=1\n~ kW=1 kVA=3\n", 3, "load.l1", "kva",
               "not supported");
}

TEST(OpenDssErrors, LoadModelOutsideOpenDssRangeIsAnError) {
  expect_error(kSource + "New Load.l1 bus1=src model=9\n", 2, "load.l1", "model", "model 9 does not exist");
}

TEST(OpenDssErrors, ZipvNeedsSevenValues) {
  expect_error(kSource + "New Load.l1 bus1=src model=8 zipv=[0.5 0.5 0 0.5 0.5 0]\n", 2, "load.l1", "zipv",
               "ZIPV needs 7 values");
}

TEST(OpenDssErrors, ZipvModelWithoutZipvIsAnError) {
  expect_error(kSource + "New Load.l1 bus1=src model=8\n", 2, "load.l1", "zipv", "needs ZIPV");
}

TEST(OpenDssErrors, NegativeVoltageBandIsAnError) {
  expect_error(kSource + "New Load.l1 bus1=src vminpu=-0.9\n", 2, "load.l1", "vminpu", "must not be negative");
}

TEST(OpenDssErrors, ControlModeOtherThanOffIsAnError) {
  expect_error(kSource + "Set controlmode=static\n", 2, "set", "controlmode", "only OFF");
}

TEST(OpenDssErrors, UnsupportedCommandIsAnError) {
  expect_error(kSource + "Sample\n", 2, "", "", "command 'Sample' not supported");
}

TEST(OpenDssErrors, UnsupportedSetOptionIsAnError) {
  expect_error(kSource + "Set mode=dynamics\n", 2, "set", "mode", "not supported");
}

TEST(OpenDssErrors, MalformedNumberIsAnError) {
  expect_error(kSource + "New Load.l1 bus1=src kW=4o\n", 2, "load.l1", "kw", "'4o' is not a number");
}

TEST(OpenDssErrors, UnterminatedBracketIsAnError) {
  expect_error(kSource + "New LineCode.c nphases=1 rmatrix=[0.1\n", 2, "", "", "unterminated '['");
}

TEST(OpenDssErrors, PropertyWithoutValueIsAnError) {
  expect_error(kSource + "New Load.l1 bus1=src kW=\n", 2, "", "", "property 'kW' has no value");
}

TEST(OpenDssErrors, MatrixWithWrongNumberOfValuesIsAnError) {
  expect_error(kSource + "New LineCode.c nphases=3 rmatrix=[1 | 2 3]\n", 2, "linecode.c", "rmatrix",
               "matrix has 3 values");
}

TEST(OpenDssErrors, UndefinedLineCodeIsAnError) {
  expect_error(kSource + "New Line.l bus1=src bus2=b linecode=nope\n", 2, "line.l", "linecode",
               "LineCode 'nope' is not defined");
}

TEST(OpenDssErrors, BadNodeSuffixIsAnError) {
  expect_error(kSource + "New Line.l bus1=src.1.x bus2=b\n", 2, "line.l", "bus1", "bad node 'x'");
}

TEST(OpenDssErrors, PositionalPropertyIsAnError) {
  expect_error(kSource + "New Line.l src b\n", 2, "line.l", "", "positional value 'src'");
}

TEST(OpenDssErrors, ContinuationWithoutElementIsAnError) {
  expect_error("~ kW=1\n", 1, "", "", "continues no element");
}

TEST(OpenDssErrors, DuplicateElementIsAnError) {
  expect_error(kSource + "New Line.l bus1=src bus2=b\nNew line.L bus1=src bus2=c\n", 3, "line.l", "",
               "already defined");
}

TEST(OpenDssErrors, LineWithoutSecondBusIsAnError) {
  expect_error(kSource + "New Line.l bus1=src\n", 2, "line.l", "bus2", "bus2 not given");
}

TEST(OpenDssErrors, PhasesDisagreeingWithLineCodeIsAnError) {
  expect_error(kSource + "New LineCode.c nphases=1 r1=1\nNew Line.l bus1=src bus2=b linecode=c phases=3\n", 3,
               "line.l", "phases", "nphases=1");
}

TEST(OpenDssErrors, UnclosedBlockCommentIsAnError) {
  expect_error(kSource + "/* never closed\nNew Line.l bus1=src bus2=b\n", 2, "", "", "never closed");
}

TEST(OpenDssErrors, ThreeWindingTransformerIsAnError) {
  expect_error(kSource + "New Transformer.t windings=3\n", 2, "transformer.t", "windings", "only 2-winding");
}

TEST(OpenDssErrors, RegControlOfUnknownTransformerIsAnError) {
  expect_error(kSource + "New RegControl.r transformer=nope winding=2\n", 2, "regcontrol.r", "transformer",
               "'nope' is not defined");
}

TEST(OpenDssErrors, MissingRedirectTargetNamesTheRedirectLine) {
  const DssError e = error_of(kSource + "Redirect does_not_exist.dss\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_NE(std::string(e.what()).find("does_not_exist.dss' does not exist"), std::string::npos) << e.what();
}

// A folder would read as nothing and a device might never end.
TEST(OpenDssErrors, RedirectToSomethingThatIsNotAFileIsAnError) {
  for (const auto& [target, problem] : {std::pair<std::string, std::string>{"/tmp", "is a folder, not a file"},
                                        {"/dev/zero", "is not a regular file"}}) {
    const DssError e = error_of(kSource + "Redirect " + target + "\n");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("'" + target + "' " + problem), std::string::npos) << e.what();
  }
}

TEST(OpenDssErrors, MissingTopFileIsAnError) {
  EXPECT_THROW(read_opendss("/nonexistent/dir/feeder.dss"), DssError);
}

// A feeder file cut at any point either reads (a shorter feeder) or raises a DssError: never
// a crash, a hang or another exception type.
TEST(OpenDssErrors, TruncatedFeederFileGivesDssErrorNeverACrash) {
  const std::filesystem::path configs = std::filesystem::path(NMG_SOURCE_DIR) / "configs" / "ieee123";
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("nmg_truncated_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* f : {"IEEELineCodes.DSS", "IEEE123Regulators.DSS", "IEEE123Loads.DSS"})
    std::filesystem::copy_file(configs / f, dir / f, std::filesystem::copy_options::overwrite_existing);
  std::ifstream in(configs / "IEEE123Master.dss", std::ios::binary);
  std::stringstream whole;
  whole << in.rdbuf();
  const std::string text = whole.str();
  int errors = 0, reads = 0;
  for (std::size_t cut = 0; cut < text.size(); cut += 37) {  // 37: a prime stride lands everywhere in a token
    std::ofstream(dir / "cut.dss", std::ios::binary) << text.substr(0, cut);
    try {
      read_opendss(dir / "cut.dss");
      ++reads;
    } catch (const DssError& e) {
      ++errors;
      EXPECT_NE(std::string(e.what()).find("cut.dss"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(errors, 0);
  EXPECT_GT(reads, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nmg::network
