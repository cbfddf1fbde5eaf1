// Runs OpenDSS commands (New, Edit, ~, Redirect, Set, ...) over statements and collects the
// element definitions. The supported commands and properties are listed in docs/network.md;
// anything else is a DssError.
#pragma once

#include "dss_lexer.hpp"
#include "dss_specs.hpp"

#include <filesystem>
#include <string_view>

namespace nmg::network::detail {

class Interpreter {
 public:
  // `where` is the statement that asked for this file (for errors); line 0 for the top file.
  void run_file(const std::filesystem::path& path, const SourceLocation& where);
  void run_text(std::string_view text, const std::filesystem::path& file);
  FeederSpec& feeder() { return feeder_; }

 private:
  enum class Kind { none, linecode, line, load, capacitor, transformer, regcontrol, vsource };
  struct Active {
    Kind kind = Kind::none;
    std::size_t index = 0;
  };

  void run_statement(const Statement& s, const std::filesystem::path& file);
  void define(const Statement& s, bool create);
  void set_options(const Statement& s);
  void open_close(const Statement& s, bool close);
  void apply(const Active& target, const Token* begin, const Token* end, const SourceLocation& where);
  Active find(Kind kind, const std::string& name) const;
  std::string element_label(const Active& a) const;

  FeederSpec feeder_;
  Active active_;
  int depth_ = 0;
};

}  // namespace nmg::network::detail
