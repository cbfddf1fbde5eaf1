#include "nmg/network/opendss_reader.hpp"

#include "dss_interpreter.hpp"
#include "network_builder.hpp"

namespace nmg::network {

Network read_opendss(const std::filesystem::path& path) {
  detail::Interpreter interpreter;
  interpreter.run_file(path, {path, 0});
  return detail::build_network(interpreter.feeder());
}

Network read_opendss_text(const std::string& text, const std::filesystem::path& virtual_path) {
  detail::Interpreter interpreter;
  interpreter.run_text(text, virtual_path);
  return detail::build_network(interpreter.feeder());
}

}  // namespace nmg::network
