// libFuzzer target: what `nmg validate` runs (the scenario parser, then the model checks) on a
// scenario file written from the fuzz input. Its answer to bad input is an InputError; any other
// exception, a crash, a hang or a sanitizer report is a bug. load_scenario reads a file (an
// entry point from text would need scenario_loader.cpp), so each input is written to one.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "nmg/core/input_error.h"
#include "nmg/models/model_checks.h"
#include "nmg/scenario/scenario_loader.h"

namespace {

namespace fs = std::filesystem;

fs::path g_dir;

void remove_dir() { fs::remove_all(g_dir); }

}  // namespace

// A private folder beside the input with the shipped scenarios, so that a seed's `extends:`
// finds its base, and a one-line feeder where they expect the IEEE 123 one: an EMT plant then
// fails at the layout check in a millisecond instead of building the whole circuit per input
// (the OpenDSS target covers the reader).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_dir = fs::temp_directory_path() / ("nmg-fuzz-scenario-" + std::to_string(::getpid()));
  fs::create_directories(g_dir / "ieee123");
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(NMG_SOURCE_DIR) / "configs")) {
    if (e.path().extension() == ".yaml") {
      fs::copy_file(e.path(), g_dir / e.path().filename(), fs::copy_options::overwrite_existing);
    }
  }
  std::ofstream(g_dir / "ieee123" / "IEEE123Master.dss") << "New Circuit.fuzz basekv=4.16 bus1=150\n";
  std::atexit(remove_dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path file = g_dir / "input.yaml";
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    nmg::models::check_models(nmg::load_scenario(file.string()));
  } catch (const nmg::InputError&) {
    // the expected answer to bad input
  }
  return 0;
}
