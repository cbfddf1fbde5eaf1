#include "dss_interpreter.hpp"

#include "nmg/network/network.hpp"

#include <filesystem>

#include "nmg/core/input_error.h"
#include "nmg/core/input_file.h"

namespace nmg::network::detail {
namespace fs = std::filesystem;

namespace {

constexpr int kMaxRedirectDepth = 32;  // a file that redirects to itself must not recurse forever

[[noreturn]] void fail(const SourceLocation& where, const std::string& problem, const std::string& element = "",
                       const std::string& property = "") {
  throw DssError(where, element, property, problem);
}

bool parse_connection(std::string_view value, const ValueContext& ctx) {  // true = delta
  const std::string v = to_lower(unquote(value));
  if (v == "wye" || v == "y" || v == "ln") return false;
  if (v == "delta" || v == "d" || v == "ll") return true;
  ctx.fail("connection '" + std::string(value) + "' is neither wye nor delta");
}

template <class Spec>
const Spec& find_like(const std::vector<Spec>& specs, std::string_view value, const ValueContext& ctx) {
  const std::string name = to_lower(unquote(value));
  for (const Spec& s : specs)
    if (s.name == name) return s;
  ctx.fail("like= names '" + name + "', which is not defined before this point");
}

// like=: this element becomes a copy of an earlier one of its class, keeping its own name
// and place of definition.
template <class Spec>
void copy_like(Spec& e, const std::vector<Spec>& specs, std::string_view value, const ValueContext& ctx) {
  const Spec& other = find_like(specs, value, ctx);
  const ElementSpec self = e;
  e = other;
  static_cast<ElementSpec&>(e) = self;
}

int parse_phases_1_or_3(std::string_view value, const ValueContext& ctx, const std::string& what) {
  const int phases = parse_int(value, ctx);
  if (phases != 1 && phases != 3) ctx.fail("only 1- and 3-phase " + what + " are supported");
  return phases;
}

double parse_positive_kv(std::string_view value, const ValueContext& ctx) {
  const double kv = parse_number(value, ctx);
  if (kv <= 0.0) ctx.fail("kV must be positive");
  return kv;
}

// bus1, phases, conn and kv of loads and capacitors. Returns false when `key` is not one of them.
bool apply_shunt(ShuntElementSpec& e, const std::string& key, std::string_view value, const ValueContext& ctx,
                 const std::string& what) {
  if (key == "bus1") {
    e.bus = parse_bus(value, ctx);
    e.has_bus = true;
  } else if (key == "phases") {
    e.phases = parse_phases_1_or_3(value, ctx, what);
  } else if (key == "conn") {
    e.delta = parse_connection(value, ctx);
  } else if (key == "kv") {
    e.kv = parse_positive_kv(value, ctx);
  } else {
    return false;
  }
  return true;
}

// Sequence (r1..c0) or matrix impedance properties shared by LineCode and Line. Returns false
// when `key` is not one of them.
bool apply_impedance(ImpedanceSpec& z, const std::string& key, std::string_view value, const ValueContext& ctx) {
  double* seq = nullptr;
  if (key == "r1") seq = &z.r1;
  else if (key == "x1") seq = &z.x1;
  else if (key == "r0") seq = &z.r0;
  else if (key == "x0") seq = &z.x0;
  else if (key == "c1") seq = &z.c1;
  else if (key == "c0") seq = &z.c0;
  if (seq != nullptr) {
    if (z.matrix_mode) {  // OpenDSS rebuilds all matrices from the sequence values
      z.matrix_mode = false;
    }
    *seq = parse_number(value, ctx);
    return true;
  }
  Eigen::MatrixXd* m = nullptr;
  if (key == "rmatrix") m = &z.r;
  else if (key == "xmatrix") m = &z.x;
  else if (key == "cmatrix") m = &z.c;
  if (m == nullptr) return false;
  z.to_matrix_mode();
  *m = parse_matrix(value, z.nphases, ctx);
  return true;
}

void set_phases(ImpedanceSpec& z, int n, const ValueContext& ctx) {
  if (n < 1 || n > 16) ctx.fail("phases must be 1..16");
  if (z.matrix_mode && z.nphases != n) ctx.fail("phases changed after the impedance matrices were given");
  z.nphases = n;
}

void apply_linecode(LineCodeSpec& e, const FeederSpec& f, const std::string& key, std::string_view value,
                    const ValueContext& ctx) {
  if (apply_impedance(e.z, key, value, ctx)) return;
  if (key == "nphases") set_phases(e.z, parse_int(value, ctx), ctx);
  else if (key == "units") e.z.unit = parse_length_unit(value, ctx);
  else if (key == "basefreq") e.base_frequency_hz = parse_number(value, ctx);
  else if (key == "like") {
    const LineCodeSpec& other = find_like(f.linecodes, value, ctx);
    e.z = other.z;
    e.base_frequency_hz = other.base_frequency_hz;
  } else ctx.fail("LineCode property not supported");
}

void apply_line(LineSpec& e, const FeederSpec& f, const std::string& key, std::string_view value,
                const ValueContext& ctx) {
  if (apply_impedance(e.z, key, value, ctx)) {
    e.impedance_from_code = false;  // impedances given on the line are per the line's own unit
    e.linecode.clear();
    return;
  }
  if (key == "bus1") {
    e.bus1 = parse_bus(value, ctx);
    e.has_bus1 = true;
  } else if (key == "bus2") {
    e.bus2 = parse_bus(value, ctx);
    e.has_bus2 = true;
  } else if (key == "linecode") {
    const std::string name = to_lower(unquote(value));
    const LineCodeSpec* code = nullptr;
    for (const LineCodeSpec& c : f.linecodes)
      if (c.name == name) code = &c;
    if (code == nullptr) ctx.fail("LineCode '" + name + "' is not defined before this line");
    e.z = code->z;
    e.linecode = name;
    e.impedance_from_code = true;
  } else if (key == "length") {
    e.length = parse_number(value, ctx);
    if (e.length <= 0.0) ctx.fail("length must be positive");
  } else if (key == "units") {
    e.length_unit = parse_length_unit(value, ctx);
  } else if (key == "phases") {
    e.phases = parse_int(value, ctx);
    e.phases_given = true;
    if (!e.impedance_from_code) set_phases(e.z, e.phases, ctx);
  } else if (key == "switch") {
    e.is_switch = parse_bool(value, ctx);
    if (e.is_switch) {  // OpenDSS side effect of switch=y; later properties may override it
      const int n = e.z.nphases;
      e.z = ImpedanceSpec{};
      e.z.nphases = n;
      e.z.r1 = e.z.x1 = e.z.r0 = e.z.x0 = 1.0;
      e.z.c1 = 1.1;
      e.z.c0 = 1.0;
      e.length = 0.001;
      e.length_unit = LengthUnit::none;
      e.impedance_from_code = false;
      e.linecode.clear();
    }
  } else if (key == "like") {
    copy_like(e, f.lines, value, ctx);
  } else {
    ctx.fail("Line property not supported");
  }
}

void apply_load(LoadSpec& e, const FeederSpec& f, const std::string& key, std::string_view value,
                const ValueContext& ctx) {
  if (apply_shunt(e, key, value, ctx, "loads")) return;
  if (key == "model") {
    e.model = parse_int(value, ctx);
    if (e.model < 1 || e.model > 8) ctx.fail("load model " + std::to_string(e.model) + " does not exist (OpenDSS has 1-8)");
  } else if (key == "vminpu" || key == "vmaxpu" || key == "vlowpu") {
    const double v = parse_number(value, ctx);
    if (v < 0.0) ctx.fail(key + " must not be negative");
    (key == "vminpu" ? e.vminpu : key == "vmaxpu" ? e.vmaxpu : e.vlowpu) = v;
  } else if (key == "cvrwatts") {
    e.cvrwatts = parse_number(value, ctx);
  } else if (key == "cvrvars") {
    e.cvrvars = parse_number(value, ctx);
  } else if (key == "zipv") {
    e.zipv = parse_number_list(value, ctx);
    if (e.zipv.size() != 7) ctx.fail("ZIPV needs 7 values (Z, I, P fractions of P and of Q, cut-off pu), got " +
                                     std::to_string(e.zipv.size()));
  } else if (key == "kw") {
    e.kw = parse_number(value, ctx);
  } else if (key == "kvar") {
    e.kvar = parse_number(value, ctx);
    e.kvar_from_pf = false;
  } else if (key == "pf") {
    e.pf = parse_number(value, ctx);
    if (e.pf == 0.0 || e.pf < -1.0 || e.pf > 1.0) ctx.fail("pf must be in [-1, 0) or (0, 1]");
    e.kvar_from_pf = true;
  } else if (key == "like") {
    copy_like(e, f.loads, value, ctx);
  } else {
    ctx.fail("Load property not supported");
  }
}

void apply_capacitor(CapacitorSpec& e, const FeederSpec& f, const std::string& key, std::string_view value,
                     const ValueContext& ctx) {
  if (apply_shunt(e, key, value, ctx, "capacitors")) return;
  if (key == "kvar") {
    const std::vector<double> steps = parse_number_list(value, ctx);
    if (steps.size() != 1) ctx.fail("capacitors with several steps are not supported");
    e.kvar = steps.front();
  } else if (key == "like") {
    copy_like(e, f.capacitors, value, ctx);
  } else {
    ctx.fail("Capacitor property not supported");
  }
}

// Applies `parse` to each item of an array property, one per winding.
template <class Fn>
void per_winding(TransformerSpec& e, std::string_view value, const ValueContext& ctx, Fn parse) {
  const std::vector<std::string> items = parse_list(value);
  if (items.size() != e.windings.size())
    ctx.fail("needs " + std::to_string(e.windings.size()) + " values, one per winding, got " +
             std::to_string(items.size()));
  for (std::size_t w = 0; w < items.size(); ++w) parse(e.windings[w], items[w]);
}

void apply_transformer(TransformerSpec& e, const FeederSpec& f, const std::string& key, std::string_view value,
                       const ValueContext& ctx) {
  WindingSpec& active = e.windings[static_cast<std::size_t>(e.active_winding)];
  if (key == "phases") {
    e.phases = parse_phases_1_or_3(value, ctx, "transformers");
  } else if (key == "windings") {
    if (parse_int(value, ctx) != 2) ctx.fail("only 2-winding transformers are supported");
  } else if (key == "wdg") {
    const int w = parse_int(value, ctx);
    if (w < 1 || w > 2) ctx.fail("wdg must be 1 or 2");
    e.active_winding = w - 1;
  } else if (key == "bus") {
    active.bus = parse_bus(value, ctx);
    active.has_bus = true;
  } else if (key == "conn") {
    active.delta = parse_connection(value, ctx);
  } else if (key == "kv") {
    active.kv = parse_number(value, ctx);
  } else if (key == "kva") {
    active.kva = parse_number(value, ctx);
  } else if (key == "%r") {
    active.r_percent = parse_number(value, ctx);
  } else if (key == "tap") {
    active.tap = parse_number(value, ctx);
  } else if (key == "buses") {
    per_winding(e, value, ctx, [&](WindingSpec& w, const std::string& v) {
      w.bus = parse_bus(v, ctx);
      w.has_bus = true;
    });
  } else if (key == "conns") {
    per_winding(e, value, ctx, [&](WindingSpec& w, const std::string& v) { w.delta = parse_connection(v, ctx); });
  } else if (key == "kvs") {
    per_winding(e, value, ctx, [&](WindingSpec& w, const std::string& v) { w.kv = parse_number(v, ctx); });
  } else if (key == "kvas") {
    per_winding(e, value, ctx, [&](WindingSpec& w, const std::string& v) { w.kva = parse_number(v, ctx); });
  } else if (key == "%rs") {
    per_winding(e, value, ctx, [&](WindingSpec& w, const std::string& v) { w.r_percent = parse_number(v, ctx); });
  } else if (key == "taps") {
    per_winding(e, value, ctx, [&](WindingSpec& w, const std::string& v) { w.tap = parse_number(v, ctx); });
  } else if (key == "xhl" || key == "x12") {
    e.xhl_percent = parse_number(value, ctx);
  } else if (key == "xht" || key == "x13" || key == "xlt" || key == "x23") {
    parse_number(value, ctx);  // third-winding reactances: no meaning for a 2-winding transformer
  } else if (key == "%loadloss") {
    const double loss = parse_number(value, ctx);  // OpenDSS splits it equally over the two windings
    for (WindingSpec& w : e.windings) w.r_percent = loss / 2.0;
  } else if (key == "ppm_antifloat" || key == "ppm") {
    e.ppm = parse_number(value, ctx);
  } else if (key == "bank") {
    e.bank = to_lower(unquote(value));
  } else if (key == "maxtap") {
    e.max_tap = parse_number(value, ctx);
  } else if (key == "mintap") {
    e.min_tap = parse_number(value, ctx);
  } else if (key == "numtaps") {
    e.num_taps = parse_int(value, ctx);
    if (e.num_taps < 1) ctx.fail("numtaps must be at least 1");
  } else if (key == "like") {
    copy_like(e, f.transformers, value, ctx);
  } else {
    ctx.fail("Transformer property not supported");
  }
}

void apply_regcontrol(RegControlSpec& e, const FeederSpec& f, const std::string& key, std::string_view value,
                      const ValueContext& ctx) {
  if (key == "transformer") e.transformer = to_lower(unquote(value));
  else if (key == "winding") e.winding = parse_int(value, ctx);
  else if (key == "vreg") e.vreg = parse_number(value, ctx);
  else if (key == "band") e.band = parse_number(value, ctx);
  else if (key == "ptratio") e.ptratio = parse_number(value, ctx);
  else if (key == "ctprim") e.ctprim = parse_number(value, ctx);
  else if (key == "r") e.r = parse_number(value, ctx);
  else if (key == "x") e.x = parse_number(value, ctx);
  else if (key == "like") {
    copy_like(e, f.regcontrols, value, ctx);
  } else ctx.fail("RegControl property not supported");
}

void apply_vsource(VsourceSpec& e, const std::string& key, std::string_view value, const ValueContext& ctx) {
  if (key == "bus1") {
    e.bus = parse_bus(value, ctx);
  } else if (key == "basekv") {
    e.base_kv = parse_number(value, ctx);
  } else if (key == "pu") {
    e.pu = parse_number(value, ctx);
  } else if (key == "angle") {
    e.angle_deg = parse_number(value, ctx);
  } else if (key == "phases") {
    e.phases = parse_phases_1_or_3(value, ctx, "sources");
  } else if (key == "r1" || key == "x1" || key == "r0" || key == "x0") {
    double& target = key == "r1" ? e.r1 : key == "x1" ? e.x1 : key == "r0" ? e.r0 : e.x0;
    target = parse_number(value, ctx);
    e.z_given = true;
  } else if (key == "mvasc3") {
    e.mva_sc3 = parse_number(value, ctx);
    e.z_given = false;
  } else if (key == "mvasc1") {
    e.mva_sc1 = parse_number(value, ctx);
    e.z_given = false;
  } else if (key == "x1r1") {
    e.x1r1 = parse_number(value, ctx);
  } else if (key == "x0r0") {
    e.x0r0 = parse_number(value, ctx);
  } else {
    ctx.fail("Vsource property not supported");
  }
}

std::string read_whole_file(const fs::path& path, const SourceLocation& where) {
  try {
    return read_input_file(path.string());
  } catch (const InputError& e) {
    fail(where, "file '" + path.string() + "' " + e.problem());
  }
}

// OpenDSS runs on case-insensitive file systems: files name each other in any case.
fs::path resolve_case(const fs::path& path) {
  std::error_code ec;
  if (fs::exists(path, ec)) return path;
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  const std::string wanted = to_lower(path.filename().string());
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec))
    if (to_lower(entry.path().filename().string()) == wanted) return entry.path();
  return path;
}

}  // namespace

void Interpreter::run_file(const fs::path& path, const SourceLocation& where) {
  if (depth_ >= kMaxRedirectDepth)
    fail(where, "redirects nest deeper than " + std::to_string(kMaxRedirectDepth) + " (a file including itself?)");
  const fs::path resolved = resolve_case(path);
  const std::string text = read_whole_file(resolved, where);
  ++depth_;
  run_text(text, resolved);
  --depth_;
}

void Interpreter::run_text(std::string_view text, const fs::path& file) {
  for (const Statement& s : lex(text, file)) run_statement(s, file);
}

void Interpreter::run_statement(const Statement& s, const fs::path& file) {
  const Token& head = s.tokens.front();
  if (!head.key.empty()) {
    // Class.Name.Property=value is OpenDSS shorthand for an edit of one property.
    const std::size_t last_dot = head.key.rfind('.');
    if (last_dot == std::string::npos || head.key.find('.') == last_dot)
      fail(s.where, "command '" + head.key + "=' not supported");
    Statement edit{{{"", "edit"}, {"", head.key.substr(0, last_dot)}, {head.key.substr(last_dot + 1), head.value}},
                   s.where};
    edit.tokens.insert(edit.tokens.end(), s.tokens.begin() + 1, s.tokens.end());
    define(edit, false);
    return;
  }
  const std::string verb = to_lower(head.value);
  if (verb == "new") return define(s, true);
  if (verb == "edit") return define(s, false);
  if (verb == "~" || verb == "more" || verb == "m") {
    if (active_.kind == Kind::none) fail(s.where, "'" + head.value + "' continues no element");
    apply(active_, s.tokens.data() + 1, s.tokens.data() + s.tokens.size(), s.where);
    return;
  }
  if (verb == "redirect" || verb == "compile") {
    if (s.tokens.size() != 2 || !s.tokens[1].key.empty()) fail(s.where, head.value + " needs exactly one file name");
    fs::path target = unquote(s.tokens[1].value);
    if (target.is_relative()) target = file.parent_path() / target;
    run_file(target, s.where);
    return;
  }
  if (verb == "set") return set_options(s);
  if (verb == "open" || verb == "close") return open_close(s, verb == "close");
  // Commands with no electrical meaning for the model: state resets, solution requests,
  // output and graphics. Listed in docs/network.md.
  static const char* const kIgnored[] = {"clear", "calcvoltagebases", "calcv", "solve", "buscoords",
                                         "show", "export", "plot"};
  for (const char* ignored : kIgnored)
    if (verb == ignored) return;
  fail(s.where, "command '" + head.value + "' not supported");
}

void Interpreter::set_options(const Statement& s) {
  if (s.tokens.size() < 2) fail(s.where, "Set needs option=value");
  for (std::size_t i = 1; i < s.tokens.size(); ++i) {
    const Token& t = s.tokens[i];
    const ValueContext ctx{s.where, "set", t.key};
    if (t.key == "defaultbasefrequency" || t.key == "defaultbasefreq") {
      feeder_.base_frequency_hz = parse_number(t.value, ctx);
      if (feeder_.base_frequency_hz <= 0.0) ctx.fail("frequency must be positive");
    } else if (t.key == "voltagebases") {
      feeder_.voltage_bases_kv = parse_number_list(t.value, ctx);
    } else if (t.key == "maxiterations") {
      // OpenDSS's iteration limit: the solver has its own (powerflow::SolveOptions::max_iterations).
      if (parse_int(t.value, ctx) < 1) ctx.fail("must be at least 1");
    } else if (t.key == "controlmode") {
      // The power flow never runs the regulator controls (taps are given), which is mode OFF.
      if (to_lower(unquote(t.value)) != "off")
        ctx.fail("only OFF is supported: the control loops do not run, taps are given (--taps)");
    } else {
      ctx.fail(t.key.empty() ? "Set needs option=value, got '" + t.value + "'" : "Set option not supported");
    }
  }
}

void Interpreter::open_close(const Statement& s, bool close) {
  if (s.tokens.size() < 2 || !s.tokens[1].key.empty()) fail(s.where, "Open/Close needs an element name");
  const std::string full = to_lower(s.tokens[1].value);
  const std::size_t dot = full.find('.');
  if (full.substr(0, dot) != "line" || dot == std::string::npos)
    fail(s.where, "Open/Close is supported for lines only", full);
  const Active target = find(Kind::line, full.substr(dot + 1));
  if (target.kind == Kind::none) fail(s.where, "no such line", full);
  for (std::size_t i = 2; i < s.tokens.size(); ++i) {
    const Token& t = s.tokens[i];
    const ValueContext ctx{s.where, full, t.key.empty() ? "term" : t.key};
    if (t.key != "term" && t.key != "terminal" && !t.key.empty()) ctx.fail("Open/Close option not supported");
    const int term = parse_int(t.value, ctx);
    if (term != 1 && term != 2) ctx.fail("a line has terminals 1 and 2");
  }
  // Opening either terminal (or both) leaves the section open on all conductors.
  feeder_.lines[target.index].closed = close;
}

Interpreter::Active Interpreter::find(Kind kind, const std::string& name) const {
  auto search = [&](const auto& specs) -> Active {
    for (std::size_t i = 0; i < specs.size(); ++i)
      if (specs[i].name == name) return {kind, i};
    return {};
  };
  switch (kind) {
    case Kind::linecode: return search(feeder_.linecodes);
    case Kind::line: return search(feeder_.lines);
    case Kind::load: return search(feeder_.loads);
    case Kind::capacitor: return search(feeder_.capacitors);
    case Kind::transformer: return search(feeder_.transformers);
    case Kind::regcontrol: return search(feeder_.regcontrols);
    case Kind::vsource: return search(feeder_.vsources);
    case Kind::none: break;
  }
  return {};
}

void Interpreter::define(const Statement& s, bool create) {
  // New Class.Name ... | New object=Class.Name ...
  if (s.tokens.size() < 2) fail(s.where, s.tokens[0].value + " needs Class.Name");
  const Token& id = s.tokens[1];
  if (!id.key.empty() && id.key != "object") fail(s.where, s.tokens[0].value + " needs Class.Name, got '" + id.key + "='");
  const std::string full = to_lower(unquote(id.value));
  const std::size_t dot = full.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == full.size())
    fail(s.where, "'" + id.value + "' is not Class.Name");
  std::string cls = full.substr(0, dot);
  const std::string name = full.substr(dot + 1);

  Kind kind = Kind::none;
  if (cls == "linecode") kind = Kind::linecode;
  else if (cls == "line") kind = Kind::line;
  else if (cls == "load") kind = Kind::load;
  else if (cls == "capacitor") kind = Kind::capacitor;
  else if (cls == "transformer") kind = Kind::transformer;
  else if (cls == "regcontrol") kind = Kind::regcontrol;
  else if (cls == "vsource") kind = Kind::vsource;
  else if (cls == "circuit") kind = Kind::vsource;  // a circuit comes with its source, Vsource.source
  else fail(s.where, "element class '" + cls + "' not supported", full);

  std::string key = name;
  if (cls == "circuit") {
    if (create) {
      if (!feeder_.circuit_name.empty()) fail(s.where, "a second circuit is defined", full);
      feeder_.circuit_name = name;
    }
    key = "source";
  }
  Active target = find(kind, key);
  if (create) {
    if (target.kind != Kind::none) fail(s.where, "already defined", full);
    const ElementSpec base{key, s.where};
    auto add = [&](auto& specs) {
      specs.emplace_back();
      static_cast<ElementSpec&>(specs.back()) = base;
      return specs.size() - 1;
    };
    switch (kind) {
      case Kind::linecode: target = {kind, add(feeder_.linecodes)}; break;
      case Kind::line: target = {kind, add(feeder_.lines)}; break;
      case Kind::load: target = {kind, add(feeder_.loads)}; break;
      case Kind::capacitor: target = {kind, add(feeder_.capacitors)}; break;
      case Kind::transformer: target = {kind, add(feeder_.transformers)}; break;
      case Kind::regcontrol: target = {kind, add(feeder_.regcontrols)}; break;
      case Kind::vsource: target = {kind, add(feeder_.vsources)}; break;
      case Kind::none: break;
    }
  } else if (target.kind == Kind::none) {
    fail(s.where, "Edit of an element that is not defined", full);
  }
  active_ = target;
  apply(target, s.tokens.data() + 2, s.tokens.data() + s.tokens.size(), s.where);
}

std::string Interpreter::element_label(const Active& a) const {
  switch (a.kind) {
    case Kind::linecode: return "linecode." + feeder_.linecodes[a.index].name;
    case Kind::line: return "line." + feeder_.lines[a.index].name;
    case Kind::load: return "load." + feeder_.loads[a.index].name;
    case Kind::capacitor: return "capacitor." + feeder_.capacitors[a.index].name;
    case Kind::transformer: return "transformer." + feeder_.transformers[a.index].name;
    case Kind::regcontrol: return "regcontrol." + feeder_.regcontrols[a.index].name;
    case Kind::vsource: return "vsource." + feeder_.vsources[a.index].name;
    case Kind::none: break;
  }
  return "";
}

void Interpreter::apply(const Active& target, const Token* begin, const Token* end, const SourceLocation& where) {
  const std::string label = element_label(target);
  for (const Token* t = begin; t != end; ++t) {
    const ValueContext ctx{where, label, t->key};
    if (t->key.empty())
      ctx.fail("positional value '" + t->value + "' not supported: write property=value");
    switch (target.kind) {
      case Kind::linecode: apply_linecode(feeder_.linecodes[target.index], feeder_, t->key, t->value, ctx); break;
      case Kind::line: apply_line(feeder_.lines[target.index], feeder_, t->key, t->value, ctx); break;
      case Kind::load: apply_load(feeder_.loads[target.index], feeder_, t->key, t->value, ctx); break;
      case Kind::capacitor: apply_capacitor(feeder_.capacitors[target.index], feeder_, t->key, t->value, ctx); break;
      case Kind::transformer:
        apply_transformer(feeder_.transformers[target.index], feeder_, t->key, t->value, ctx);
        break;
      case Kind::regcontrol: apply_regcontrol(feeder_.regcontrols[target.index], feeder_, t->key, t->value, ctx); break;
      case Kind::vsource: apply_vsource(feeder_.vsources[target.index], t->key, t->value, ctx); break;
      case Kind::none: break;
    }
  }
}

}  // namespace nmg::network::detail
