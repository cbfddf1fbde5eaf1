// libFuzzer target: the OpenDSS reader on the fuzz input as one feeder file. Its answer to bad
// input is a DssError; any other exception, a crash, a hang or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "nmg/network/opendss_reader.hpp"

// In no folder that exists: a relative Redirect fails at once instead of reading real files.
constexpr const char* kVirtualPath = "/nonexistent-nmg-fuzz/feeder.dss";

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)nmg::network::read_opendss_text(text, kVirtualPath);
  } catch (const nmg::network::DssError&) {
    // the reader's answer to bad input
  }
  return 0;
}
