#include "dss_lexer.hpp"

#include <cctype>

namespace nmg::network::detail {
namespace {

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

char closing_of(char open) {
  switch (open) {
    case '[': return ']';
    case '(': return ')';
    case '{': return '}';
    case '"': return '"';
    case '\'': return '\'';
    default: return '\0';
  }
}

// Removes a trailing `!` or `//` comment that is not inside brackets or quotes.
std::string_view strip_comment(std::string_view line) {
  char quote = '\0';
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != '\0') {
      if (c == quote) quote = '\0';
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    else if (c == '!') return line.substr(0, i);
    else if (c == '/' && i + 1 < line.size() && line[i + 1] == '/') return line.substr(0, i);
  }
  return line;
}

class LineScanner {
 public:
  LineScanner(std::string_view line, const SourceLocation& where) : line_(line), where_(where) {}

  std::vector<Token> scan() {
    std::vector<Token> tokens;
    while (skip_separators()) {
      if (line_[pos_] == '=') fail("'=' with no property name before it");
      std::string word = read_word();
      skip_blanks();
      if (pos_ < line_.size() && line_[pos_] == '=') {
        ++pos_;
        skip_blanks();
        if (pos_ >= line_.size() || line_[pos_] == ',') fail("property '" + word + "' has no value after '='");
        std::string value = read_word();
        tokens.push_back({lower(word), std::move(value)});
      } else {
        tokens.push_back({"", std::move(word)});
      }
    }
    return tokens;
  }

 private:
  static std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  }

  [[noreturn]] void fail(const std::string& problem) const { throw DssError(where_, "", "", problem); }

  void skip_blanks() {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
  }
  // Blanks and commas separate tokens; returns false at the end of the line.
  bool skip_separators() {
    while (pos_ < line_.size() && (is_space(line_[pos_]) || line_[pos_] == ',')) ++pos_;
    return pos_ < line_.size();
  }

  // A bracketed or quoted group (with its delimiters), or a bare word up to a separator or '='.
  std::string read_word() {
    const std::size_t start = pos_;
    const char close = closing_of(line_[pos_]);
    if (close != '\0') {
      const char open = line_[pos_];
      int depth = 0;
      for (; pos_ < line_.size(); ++pos_) {
        const char c = line_[pos_];
        if (c == close && (depth == 1 || open == close) && pos_ > start) {
          ++pos_;
          return std::string(line_.substr(start, pos_ - start));
        }
        if (c == open) ++depth;
        else if (c == close) --depth;
      }
      fail(std::string("unterminated '") + open + "' (missing '" + close + "')");
    }
    while (pos_ < line_.size() && !is_space(line_[pos_]) && line_[pos_] != ',' && line_[pos_] != '=') ++pos_;
    return std::string(line_.substr(start, pos_ - start));
  }

  std::string_view line_;
  SourceLocation where_;
  std::size_t pos_ = 0;
};

}  // namespace

std::vector<Statement> lex(std::string_view text, const std::filesystem::path& file) {
  std::vector<Statement> statements;
  int line_number = 0;
  int block_start = 0;  // line of an open /* block, 0 when none
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);

    std::size_t first = 0;
    while (first < line.size() && is_space(line[first])) ++first;
    const std::string_view trimmed = line.substr(first);
    if (block_start != 0) {
      if (trimmed.find("*/") != std::string_view::npos) block_start = 0;
      if (end == text.size()) break;
      continue;
    }
    if (trimmed.substr(0, 2) == "/*") {
      if (trimmed.find("*/", 2) == std::string_view::npos) block_start = line_number;
      if (end == text.size()) break;
      continue;
    }
    const SourceLocation where{file, line_number};
    std::vector<Token> tokens = LineScanner(strip_comment(trimmed), where).scan();
    if (!tokens.empty()) statements.push_back({std::move(tokens), where});
    if (end == text.size()) break;
  }
  if (block_start != 0)
    throw DssError({file, block_start}, "", "", "block comment '/*' is never closed with '*/'");
  return statements;
}

}  // namespace nmg::network::detail
