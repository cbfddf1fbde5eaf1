// Splits OpenDSS text into statements of tokens. Knows comments, brackets and quotes; knows
// nothing about commands or elements (dss_interpreter.cpp does).
#pragma once

#include "nmg/network/dss_error.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace nmg::network::detail {

// `key=value`, or a positional value when key is empty. Keys are lower case; values keep their
// case and their enclosing brackets or quotes (value parsers need them, e.g. RPN "(8 1000 /)").
struct Token {
  std::string key;
  std::string value;
};

struct Statement {
  std::vector<Token> tokens;
  SourceLocation where;
};

// Physical lines of one file turned into statements: comments removed (`!`, `//`, and `/* */`
// blocks that start a line), empty lines dropped. Throws DssError on an unterminated bracket,
// quote or block comment, and on a `=` with no key or no value.
std::vector<Statement> lex(std::string_view text, const std::filesystem::path& file);

}  // namespace nmg::network::detail
