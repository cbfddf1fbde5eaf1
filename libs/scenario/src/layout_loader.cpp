#include "nmg/scenario/layout_loader.h"

#include <numeric>
#include <set>

#include "nmg/scenario/yaml_field.h"

namespace nmg {
namespace {

class LayoutReader {
 public:
  explicit LayoutReader(feeder::NmgLayout& layout) : layout_(layout) {}

  // The field's text, remembered with its line for the feeder's checks.
  std::string text(const YamlField& f) {
    const std::string value = f.as_string();
    if (value.empty()) f.fail("must not be empty");
    seen(f);
    return value;
  }
  void seen(const YamlField& f) { layout_.field_lines[f.path()] = f.where(); }

  void read_transformer(const YamlField& f, feeder::SlotTransformer& t) {
    if (!f.present()) return;
    f.allow_keys({"lv_kv", "hv_kv", "x_percent", "r_percent"});
    seen(f);
    auto value = [&](const char* key, double lo, double hi, double& out) {
      if (!f[key].present()) return;
      out = f[key].as_double_in(lo, hi);
      seen(f[key]);
    };
    value("lv_kv", 1e-3, 1e3, t.lv_kv);
    value("hv_kv", 1e-3, 1e3, t.hv_kv);
    value("x_percent", 0.01, 50.0, t.x_percent);
    value("r_percent", 0.0, 50.0, t.r_percent);
  }

  // rating_kva and transformer, over what `mg` holds already (the defaults).
  void read_inverter(const YamlField& f, feeder::Microgrid& mg, bool with_bus) {
    if (with_bus) {
      f.allow_keys({"bus", "rating_kva", "transformer"});
      mg.pcc_bus = text(f.required("bus"));
    } else {
      f.allow_keys({"rating_kva", "transformer"});
    }
    if (f["rating_kva"].present()) {
      mg.rating_kva = f["rating_kva"].as_double_in(1e-3, 1e6);
      seen(f["rating_kva"]);
    }
    read_transformer(f["transformer"], mg.transformer);
  }

  void read_microgrids(const YamlField& f, const feeder::Microgrid& defaults) {
    seen(f);
    std::set<std::string> names;
    f.for_each([&](const YamlField& m) {
      m.allow_keys({"name", "buses", "inverter"});
      feeder::Microgrid mg = defaults;
      mg.name = text(m.required("name"));
      if (!names.insert(mg.name).second) m["name"].fail("microgrid '" + mg.name + "' is defined twice");
      const YamlField buses = m.required("buses");
      seen(buses);
      buses.for_each([&](const YamlField& b) { mg.buses.push_back(text(b)); });
      if (mg.buses.empty()) buses.fail("must list the microgrid's buses");
      read_inverter(m.required("inverter"), mg, true);
      layout_.microgrids.push_back(std::move(mg));
    });
    if (layout_.microgrids.empty()) f.fail("must list at least one microgrid");
  }

  std::string microgrid_name(const YamlField& f) {
    const std::string name = text(f);
    for (const feeder::Microgrid& mg : layout_.microgrids)
      if (mg.name == name) return name;
    f.fail("'" + name + "' is not one of the layout's microgrids");
  }

  void read_breakers(const YamlField& f) {
    if (f.present()) seen(f);
    std::set<std::string> names;
    f.for_each([&](const YamlField& b) {
      b.allow_keys({"name", "mg_a", "mg_b", "bus_a", "bus_b", "switch_line", "series_on_line", "closed"});
      feeder::InterMgBreaker br;
      br.name = text(b.required("name"));
      if (!names.insert(br.name).second) b["name"].fail("breaker '" + br.name + "' is defined twice");
      br.mg_a = microgrid_name(b.required("mg_a"));
      br.mg_b = microgrid_name(b.required("mg_b"));
      if (br.mg_a == br.mg_b) b["mg_b"].fail("a breaker joins two different microgrids, not " + br.mg_a + " to itself");
      br.bus_a = text(b.required("bus_a"));
      br.bus_b = text(b.required("bus_b"));
      br.switch_line = text(b.required("switch_line"));
      if (b["series_on_line"].present()) br.series_on_line = text(b["series_on_line"]);
      br.closed = b["closed"].as_bool_or(false);
      layout_.breakers.push_back(std::move(br));
    });
  }

  void read_ties(const YamlField& f) {
    f.for_each([&](const YamlField& t) {
      t.allow_keys({"switch_line", "bus_a", "bus_b", "closed"});
      layout_.ties.push_back({text(t.required("switch_line")), text(t.required("bus_a")), text(t.required("bus_b")),
                              t["closed"].as_bool_or(false)});
    });
  }

  void read_communication(const YamlField& f) {
    if (f.present()) seen(f);
    f.allow_keys({"graph", "edges"});
    const std::string graph = f["graph"].as_string_or("mg_adjacency");
    if (graph == "explicit") {
      auto& edges = layout_.communication_edges.emplace();
      f.required("edges").for_each([&](const YamlField& e) {
        if (e.size() != 2) e.fail("must be a pair [microgrid_a, microgrid_b]");
        edges.emplace_back(microgrid_name(e.at(0)), microgrid_name(e.at(1)));
      });
    } else if (graph == "mg_adjacency") {
      if (f["edges"].present()) f["edges"].fail("only allowed with graph: explicit");
    } else {
      f["graph"].fail("must be mg_adjacency or explicit, not '" + graph + "'");
    }
    check_connected(f);
  }

  // Phase consensus needs a connected graph (paper Sec. II-C).
  void check_connected(const YamlField& f) {
    std::vector<std::size_t> root(layout_.microgrids.size());
    std::iota(root.begin(), root.end(), 0);
    auto find = [&](std::size_t a) {
      while (root[a] != a) a = root[a];
      return a;
    };
    for (const auto& [a, b] : layout_.communication_graph()) root[find(a)] = find(b);
    for (std::size_t k = 1; k < root.size(); ++k)
      if (find(k) != find(0)) {
        const std::string graph = layout_.communication_edges ? "the communication graph" : "the MG adjacency (graph: mg_adjacency)";
        const YamlField at = layout_.communication_edges ? f["edges"] : f;
        throw InputError(f.file(), at.present() ? at.where() : "communication",
                         graph + " is not connected: " + layout_.microgrids[k].name + " cannot reach " +
                             layout_.microgrids[0].name + " (phase consensus needs a connected graph, paper Sec. II-C)");
      }
  }

 private:
  feeder::NmgLayout& layout_;
};

}  // namespace

feeder::NmgLayout load_nmg_layout(const std::string& file) {
  const YamlField root = YamlField::load_file(file);
  root.allow_keys({"inverter_defaults", "microgrids", "breakers", "ties", "grid_switch", "substation_buses",
                   "communication"});
  feeder::NmgLayout layout;
  layout.source_file = file;
  LayoutReader r(layout);
  feeder::Microgrid defaults;
  r.read_inverter(root["inverter_defaults"], defaults, false);
  r.read_microgrids(root.required("microgrids"), defaults);
  r.read_breakers(root["breakers"]);
  r.read_ties(root["ties"]);
  const YamlField grid = root.required("grid_switch");
  grid.allow_keys({"switch_line", "series_on_line", "at_bus", "closed"});
  layout.grid_switch = r.text(grid.required("switch_line"));
  if (grid["series_on_line"].present()) {
    layout.grid_switch_series_on_line = r.text(grid["series_on_line"]);
    layout.grid_switch_at_bus = r.text(grid.required("at_bus"));
  } else if (grid["at_bus"].present()) {
    grid["at_bus"].fail("is the substation end of series_on_line, which is missing");
  }
  layout.grid_switch_closed = grid["closed"].as_bool_or(false);
  root["substation_buses"].for_each([&](const YamlField& b) { layout.substation_buses.push_back(r.text(b)); });
  r.read_communication(root["communication"]);
  return layout;
}

}  // namespace nmg
