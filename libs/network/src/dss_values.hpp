// Parsers for OpenDSS property values. Each throws DssError with the caller's context.
#pragma once

#include "nmg/network/dss_error.hpp"

#include <Eigen/Dense>

#include <string>
#include <string_view>
#include <vector>

namespace nmg::network::detail {

// Where a value came from, so that a bad value names file, line, element and property.
struct ValueContext {
  SourceLocation where;
  std::string element;
  std::string property;
  [[noreturn]] void fail(const std::string& problem) const;
};

// A bus reference `name[.n1.n2...]`: name lower case, nodes as written (may be empty).
struct BusSpec {
  std::string name;
  std::vector<int> nodes;
};

enum class LengthUnit { none, mi, kft, km, m, ft, in, cm };

// Plain number, or an RPN expression in parentheses such as "(8 1000 /)".
double parse_number(std::string_view value, const ValueContext& ctx);
int parse_int(std::string_view value, const ValueContext& ctx);
bool parse_bool(std::string_view value, const ValueContext& ctx);
// Items of "[a b, c]", "(a b)", "{a b}", quoted or bare; '|' separators are dropped.
std::vector<std::string> parse_list(std::string_view value);
std::vector<double> parse_number_list(std::string_view value, const ValueContext& ctx);
// Symmetric n x n matrix from its lower triangle (rows separated by '|' or not) or all n*n values.
Eigen::MatrixXd parse_matrix(std::string_view value, int n, const ValueContext& ctx);
BusSpec parse_bus(std::string_view value, const ValueContext& ctx);
LengthUnit parse_length_unit(std::string_view value, const ValueContext& ctx);
double meters_per(LengthUnit unit);  // 0 for none
std::string unquote(std::string_view value);

}  // namespace nmg::network::detail
