#pragma once
// A circuit under construction: named nodes and the components between them.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "nmg/emt/component.hpp"

namespace nmg::emt {

class Circuit {
 public:
  NodeIndex add_node(std::string name);
  /// Three nodes name.1, name.2, name.3 (OpenDSS node numbering).
  Nodes<3> add_three_phase_bus(const std::string& name);

  /// Adds a component; the reference stays valid for the life of the simulation.
  template <class T, class... Args>
  T& add(Args&&... args) {
    auto owned = std::make_unique<T>(std::forward<Args>(args)...);
    T& ref = *owned;
    components_.push_back(std::move(owned));
    return ref;
  }

  int node_count() const { return static_cast<int>(node_names_.size()); }
  const std::string& node_name(NodeIndex n) const;
  const std::vector<std::unique_ptr<Component>>& components() const { return components_; }

 private:
  std::vector<std::string> node_names_;
  std::vector<std::unique_ptr<Component>> components_;
};

}  // namespace nmg::emt
