#include "dss_values.hpp"

#include "nmg/network/network.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

namespace nmg::network::detail {

void ValueContext::fail(const std::string& problem) const { throw DssError(where, element, property, problem); }

std::string unquote(std::string_view value) {
  if (value.size() >= 2) {
    const char a = value.front();
    const char b = value.back();
    if ((a == '"' && b == '"') || (a == '\'' && b == '\'') || (a == '[' && b == ']') || (a == '{' && b == '}'))
      return std::string(value.substr(1, value.size() - 2));
  }
  return std::string(value);
}

namespace {

bool to_double(std::string_view text, double& out) {
  if (text.empty()) return false;
  if (text.front() == '+') text.remove_prefix(1);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(out);
}

std::string trim(std::string_view s) {
  std::size_t a = 0;
  std::size_t b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a])) != 0) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1])) != 0) --b;
  return std::string(s.substr(a, b - a));
}

// OpenDSS in-line RPN: numbers and + - * / only (enough for "(8 1000 /)"-style scaling).
double eval_rpn(std::string_view body, const ValueContext& ctx) {
  std::vector<double> stack;
  for (const std::string& item : parse_list(body)) {
    double number = 0.0;
    if (to_double(item, number)) {
      stack.push_back(number);
      continue;
    }
    if (item.size() != 1 || std::string_view("+-*/").find(item[0]) == std::string_view::npos)
      ctx.fail("RPN expression has '" + item + "', only numbers and + - * / are supported");
    if (stack.size() < 2) ctx.fail("RPN operator '" + item + "' needs two operands");
    const double y = stack.back();
    stack.pop_back();
    double& x = stack.back();
    switch (item[0]) {
      case '+': x += y; break;
      case '-': x -= y; break;
      case '*': x *= y; break;
      default:
        if (y == 0.0) ctx.fail("RPN expression divides by zero");
        x /= y;
    }
  }
  if (stack.size() != 1) ctx.fail("RPN expression does not reduce to one number");
  return stack.front();
}

}  // namespace

double parse_number(std::string_view value, const ValueContext& ctx) {
  std::string text = trim(value);
  if (text.size() >= 2 && text.front() == '(' && text.back() == ')') {
    const std::string body = text.substr(1, text.size() - 2);
    double plain = 0.0;
    if (to_double(trim(body), plain)) return plain;
    return eval_rpn(body, ctx);
  }
  text = trim(unquote(text));
  double out = 0.0;
  if (!to_double(text, out)) ctx.fail("'" + std::string(value) + "' is not a number");
  return out;
}

int parse_int(std::string_view value, const ValueContext& ctx) {
  const double x = parse_number(value, ctx);
  if (std::floor(x) != x || std::abs(x) > 1e9) ctx.fail("'" + std::string(value) + "' is not an integer");
  return static_cast<int>(x);
}

bool parse_bool(std::string_view value, const ValueContext& ctx) {
  const std::string v = to_lower(unquote(value));
  if (v == "y" || v == "yes" || v == "t" || v == "true") return true;
  if (v == "n" || v == "no" || v == "f" || v == "false") return false;
  ctx.fail("'" + std::string(value) + "' is not yes/no");
}

std::vector<std::string> parse_list(std::string_view value) {
  std::string body = trim(value);
  if (body.size() >= 2) {
    const char a = body.front();
    const char b = body.back();
    if ((a == '[' && b == ']') || (a == '(' && b == ')') || (a == '{' && b == '}') || (a == '"' && b == '"') ||
        (a == '\'' && b == '\''))
      body = body.substr(1, body.size() - 2);
  }
  std::vector<std::string> items;
  std::string current;
  for (const char c : body) {
    if (std::isspace(static_cast<unsigned char>(c)) != 0 || c == ',' || c == '|') {
      if (!current.empty()) items.push_back(std::move(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) items.push_back(std::move(current));
  return items;
}

std::vector<double> parse_number_list(std::string_view value, const ValueContext& ctx) {
  std::vector<double> out;
  for (const std::string& item : parse_list(value)) out.push_back(parse_number(item, ctx));
  return out;
}

Eigen::MatrixXd parse_matrix(std::string_view value, int n, const ValueContext& ctx) {
  const std::vector<double> v = parse_number_list(value, ctx);
  const auto count = static_cast<std::size_t>(n);
  Eigen::MatrixXd m(n, n);
  if (v.size() == count * (count + 1) / 2) {
    std::size_t k = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) m(i, j) = m(j, i) = v[k++];
  } else if (v.size() == count * count) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m(i, j) = v[static_cast<std::size_t>(i * n + j)];
    if (!m.isApprox(m.transpose())) ctx.fail("full matrix is not symmetric");
  } else {
    ctx.fail("matrix has " + std::to_string(v.size()) + " values; a " + std::to_string(n) + "-phase matrix needs " +
             std::to_string(count * (count + 1) / 2) + " (lower triangle) or " + std::to_string(count * count));
  }
  return m;
}

BusSpec parse_bus(std::string_view value, const ValueContext& ctx) {
  const std::string text = trim(unquote(value));
  BusSpec spec;
  const std::size_t dot = text.find('.');
  spec.name = to_lower(text.substr(0, dot));
  if (spec.name.empty()) ctx.fail("bus name is empty in '" + text + "'");
  if (dot == std::string::npos) return spec;
  std::size_t pos = dot;
  while (pos != std::string::npos) {
    const std::size_t next = text.find('.', pos + 1);
    const std::string part = text.substr(pos + 1, next == std::string::npos ? std::string::npos : next - pos - 1);
    int node = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), node);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size() || node < 0)
      ctx.fail("bad node '" + part + "' in bus '" + text + "'");
    spec.nodes.push_back(node);
    pos = next;
  }
  return spec;
}

LengthUnit parse_length_unit(std::string_view value, const ValueContext& ctx) {
  const std::string v = to_lower(unquote(value));
  if (v == "none") return LengthUnit::none;
  if (v == "mi") return LengthUnit::mi;
  if (v == "kft") return LengthUnit::kft;
  if (v == "km") return LengthUnit::km;
  if (v == "m") return LengthUnit::m;
  if (v == "ft") return LengthUnit::ft;
  if (v == "in") return LengthUnit::in;
  if (v == "cm") return LengthUnit::cm;
  ctx.fail("unknown length unit '" + std::string(value) + "' (mi, kft, km, m, ft, in, cm, none)");
}

double meters_per(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::mi: return 1609.344;
    case LengthUnit::kft: return 304.8;
    case LengthUnit::km: return 1000.0;
    case LengthUnit::m: return 1.0;
    case LengthUnit::ft: return 0.3048;
    case LengthUnit::in: return 0.0254;
    case LengthUnit::cm: return 0.01;
    case LengthUnit::none: break;
  }
  return 0.0;
}

}  // namespace nmg::network::detail
