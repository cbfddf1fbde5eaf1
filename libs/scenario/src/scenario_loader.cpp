#include "nmg/scenario/scenario_loader.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "nmg/scenario/fault_loader.h"
#include "nmg/scenario/layout_loader.h"
#include "nmg/scenario/scenario_checks.h"
#include "nmg/scenario/scenario_parameters.h"
#include "nmg/scenario/yaml_field.h"

namespace nmg {

namespace {

constexpr double kMs = 1.0e6;
constexpr double kS = 1.0e9;

std::uint16_t as_id(const YamlField& f) { return static_cast<std::uint16_t>(f.as_int_in(1, kMaxIds)); }

LinkParams read_link_params(const YamlField& f, const LinkParams& base) {
  LinkParams p = base;
  if (!f.present()) return p;
  if (f["latency_ms"].present()) p.latency_ns = f["latency_ms"].as_duration_ns(kMs);
  if (f["jitter_ms"].present()) p.jitter_ns = f["jitter_ms"].as_duration_ns(kMs);
  if (f["loss"].present()) p.loss_probability = f["loss"].as_double_in(0.0, 1.0);
  f["outages_s"].for_each([&](const YamlField& w) {
    if (w.size() != 2) w.fail("must be [start_s, end_s]");
    OutageWindow o{w.at(0).as_duration_ns(kS), w.at(1).as_duration_ns(kS)};
    if (o.end_ns <= o.start_ns) w.fail("end must be after start");
    p.outages.push_back(o);
  });
  return p;
}

void read_time(const YamlField& f, TimeConfig& t) {
  params::read_section(f, time_parameters(), t);
  if (t.control_period_ns % t.emt_step_ns != 0) {
    f["emt_step_us"].fail("must divide the control period exactly (" + std::to_string(t.control_period_ns) +
                          " ns is not a multiple of " + std::to_string(t.emt_step_ns) + " ns)");
  }
}

// IBR k + 1 is microgrid k's (layout.microgrids[k]).
void read_layout_graph(const YamlField& f, const Scenario& s, CommunicationConfig& c) {
  for (const char* key : {"graph", "edges"})
    if (f[key].present()) f[key].fail("is the layout's (its communication graph)");
  for (const auto& [a, b] : s.layout->communication_graph())
    c.edges.emplace_back(static_cast<std::uint16_t>(a + 1), static_cast<std::uint16_t>(b + 1));
}

void read_communication(const YamlField& f, const Scenario& s, CommunicationConfig& c) {
  params::read_section(f, communication_parameters(), c, {"graph", "edges", "agent_link", "relay_link", "links"});
  const std::string graph = f["graph"].as_string_or("mg_adjacency");
  if (s.layout) {
    read_layout_graph(f, s, c);
  } else if (graph == "explicit") {
    f.required("edges").for_each([&](const YamlField& e) {
      if (e.size() != 2) e.fail("must be a pair [ibr_a, ibr_b]");
      c.edges.emplace_back(as_id(e.at(0)), as_id(e.at(1)));
    });
  } else if (graph == "mg_adjacency") {
    if (f["edges"].present()) f["edges"].fail("only allowed with graph: explicit");
    // IBRs are neighbours when their MGs share a breaker or are the same MG.
    for (std::size_t a = 0; a < s.ibrs.size(); ++a) {
      for (std::size_t b = a + 1; b < s.ibrs.size(); ++b) {
        const auto ma = s.ibrs[a].mg, mb = s.ibrs[b].mg;
        bool adjacent = ma == mb;
        for (const auto& br : s.breakers) {
          adjacent = adjacent || (br.mg_a == ma && br.mg_b == mb) || (br.mg_a == mb && br.mg_b == ma);
        }
        if (adjacent) c.edges.emplace_back(s.ibrs[a].id, s.ibrs[b].id);
      }
    }
  } else {
    f["graph"].fail("must be mg_adjacency or explicit, not '" + graph + "'");
  }
  for (const char* key : {"agent_link", "relay_link"}) {
    f[key].allow_keys({"latency_ms", "jitter_ms", "loss", "outages_s"});
  }
  c.default_agent_link = read_link_params(f["agent_link"], LinkParams{});
  c.default_relay_link = read_link_params(f["relay_link"], LinkParams{});
  f["links"].for_each([&](const YamlField& l) {
    l.allow_keys({"from", "to", "to_relay", "latency_ms", "jitter_ms", "loss", "outages_s"});
    DirectedLinkConfig d;
    d.from_ibr = as_id(l.required("from"));
    if (l["to"].present() == l["to_relay"].present()) l.fail("needs exactly one of 'to' (an IBR) or 'to_relay'");
    if (l["to"].present()) d.to_ibr = as_id(l["to"]);
    else d.to_relay = as_id(l["to_relay"]);
    d.params = read_link_params(l, d.to_ibr ? c.default_agent_link : c.default_relay_link);
    c.links.push_back(d);
  });
}

void read_dds(const YamlField& f, DdsConfig& d) {
  params::read_section(f, dds_parameters(), d);
  if (d.heartbeat_ns * 2 > d.lease_ns) f["heartbeat_ms"].fail("must be at most half of lease_ms");
}

void read_setpoints(const YamlField& i, IbrConfig& c) {
  if (i["p_star_kw"].present()) c.p_star_w = 1.0e3 * i["p_star_kw"].as_double_in(-1.0e6, 1.0e6);
  if (i["q_star_kvar"].present()) c.q_star_var = 1.0e3 * i["q_star_kvar"].as_double_in(-1.0e6, 1.0e6);
}

// A relative layout path is taken from the folder of the scenario file that writes it
// (a base's is made absolute by the extends loader).
std::string layout_path(const Scenario& s, const YamlField& f) {
  const std::filesystem::path given = f.as_string();
  const std::filesystem::path path =
      given.is_absolute() ? given : std::filesystem::path(s.source_file).parent_path() / given;
  if (!std::filesystem::is_regular_file(path)) f.fail("layout file '" + path.string() + "' does not exist");
  return path.lexically_normal().string();
}

// With a layout, microgrid k, its IBR and breaker k have id k + 1, in the layout's order; the
// scenario's `ibrs` only add each IBR's own setpoints and name.
void read_layout_topology(const YamlField& root, Scenario& s) {
  const std::string path = layout_path(s, root["layout"]);
  const std::string chain = " (the layout of " + s.source_file + ")";  // errors name both files
  try {
    s.layout = load_nmg_layout(path);
  } catch (const InputError& e) {
    throw InputError(e.file() + chain, e.field(), e.problem());
  }
  s.layout->source_file = path + chain;
  const feeder::NmgLayout& layout = *s.layout;
  const std::string from_layout = "is the layout's (" + path + ")";
  for (const char* key : {"microgrids", "breakers"})
    if (root[key].present()) root[key].fail(from_layout);
  for (std::size_t k = 0; k < layout.microgrids.size(); ++k) {
    const feeder::Microgrid& mg = layout.microgrids[k];
    const auto id = static_cast<std::uint16_t>(k + 1);
    s.microgrids.push_back({id, mg.name});
    IbrConfig c;
    c.id = id;
    c.name = "IBR" + std::to_string(id);
    c.mg = id;
    c.bus = mg.pcc_bus;
    c.rating_va = 1.0e3 * mg.rating_kva;
    s.ibrs.push_back(c);
  }
  std::set<std::uint16_t> given;
  root["ibrs"].for_each([&](const YamlField& i) {
    for (const char* key : {"mg", "bus", "rating_kva"})
      if (i[key].present()) i[key].fail(from_layout);
    i.allow_keys({"id", "name", "p_star_kw", "q_star_kvar"});
    const std::uint16_t id = as_id(i.required("id"));
    if (id > s.ibrs.size()) {
      i["id"].fail("the layout has IBRs 1.." + std::to_string(s.ibrs.size()) + " (one per microgrid, in its order)");
    }
    if (!given.insert(id).second) i["id"].fail("duplicate id " + std::to_string(id));
    IbrConfig& c = s.ibrs[id - 1u];
    c.name = i["name"].as_string_or(c.name);
    read_setpoints(i, c);
  });
  for (std::size_t k = 0; k < layout.breakers.size(); ++k) {
    const feeder::InterMgBreaker& b = layout.breakers[k];
    s.breakers.push_back({static_cast<std::uint16_t>(k + 1), b.name,
                          static_cast<std::uint16_t>(layout.microgrid_index(b.mg_a) + 1),
                          static_cast<std::uint16_t>(layout.microgrid_index(b.mg_b) + 1), b.closed});
  }
}

void read_topology(const YamlField& root, Scenario& s) {
  if (root["layout"].present()) return read_layout_topology(root, s);
  root.required("microgrids").for_each([&](const YamlField& m) {
    m.allow_keys({"id", "name"});
    s.microgrids.push_back({as_id(m.required("id")), m["name"].as_string_or("")});
  });
  root.required("ibrs").for_each([&](const YamlField& i) {
    i.allow_keys({"id", "name", "mg", "bus", "rating_kva", "p_star_kw", "q_star_kvar"});
    IbrConfig c;
    c.id = as_id(i.required("id"));
    c.name = i["name"].as_string_or("IBR" + std::to_string(c.id));
    c.mg = as_id(i.required("mg"));
    c.bus = i["bus"].as_string_or("");
    if (i["rating_kva"].present()) c.rating_va = 1.0e3 * i["rating_kva"].as_double_in(1.0e-3, 1.0e6);
    read_setpoints(i, c);
    s.ibrs.push_back(c);
  });
  root["breakers"].for_each([&](const YamlField& b) {
    b.allow_keys({"id", "name", "mg_a", "mg_b", "initially_closed"});
    BreakerConfig c;
    c.id = as_id(b.required("id"));
    c.name = b["name"].as_string_or("BRK" + std::to_string(c.id));
    c.mg_a = as_id(b.required("mg_a"));
    c.mg_b = as_id(b.required("mg_b"));
    c.initially_closed = b["initially_closed"].as_bool_or(false);
    s.breakers.push_back(c);
  });
}

// `model: <name>` of a map and its models' sections: the registry (libs/models)
// knows the names, so check_models refuses unknown ones, listing the known.
ModelChoice read_model_choice(const YamlField& map, std::vector<std::string> own_keys) {
  ModelChoice c;
  c.map = map;
  c.name_field = map["model"];
  c.name = c.name_field.as_string_or(c.name);
  own_keys.push_back("model");
  for (const std::string& key : map.keys()) {
    if (std::find(own_keys.begin(), own_keys.end(), key) == own_keys.end()) c.sections.emplace(key, map[key]);
  }
  c.own_keys = std::move(own_keys);
  return c;
}

void read_models(const YamlField& root, Scenario& s) {
  const YamlField plant = root["plant"];
  params::read_section(plant["command_limits"], command_limit_parameters(), s.command_limits);
  params::read_section(plant["standin"], standin_parameters(), s.standin);
  s.plant_model = read_model_choice(plant, {"standin", "command_limits"});
  s.agent_model = read_model_choice(root["agents"], {});
  s.relay_model = read_model_choice(root["relays"], {});
  params::read_section(root["output"], output_parameters(), s);
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  const YamlField root = YamlField::load_file(path);
  root.allow_keys({"name", "seed", "time", "communication", "dds", "security", "hosts", "layout", "microgrids", "ibrs",
                   "breakers", "plant", "agents", "relays", "output", "faults", "fault_points", "policies"});
  Scenario s;
  s.source_file = path;
  s.name = root.required("name").as_string();
  if (root["seed"].present()) s.seed = static_cast<std::uint64_t>(root["seed"].as_int_in(0, INT64_MAX));
  read_time(root["time"], s.time);
  read_topology(root, s);
  read_communication(root["communication"], s, s.communication);
  read_dds(root["dds"], s.dds);
  params::read_section(root["security"], security_parameters(), s.security);
  params::read_section(root["hosts"], hosts_parameters(), s.hosts);
  read_models(root, s);
  check_scenario(s);
  read_faults(root["faults"], s);  // refers to the checked topology and graph
  read_fault_points(root["fault_points"], s);
  read_policies(root["policies"], s);
  return s;
}

}  // namespace nmg
