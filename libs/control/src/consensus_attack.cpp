#include "nmg/control/consensus_attack.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace nmg::control {

const std::vector<std::pair<std::string, ConsensusField>>& consensus_field_names() {
  static const std::vector<std::pair<std::string, ConsensusField>> names = {
      {"omega_secondary", ConsensusField::omega_secondary}, {"q_ratio", ConsensusField::q_ratio},
      {"theta", ConsensusField::theta},                     {"omega", ConsensusField::omega},
      {"p_star_islanded", ConsensusField::p_star_islanded}, {"q_star_islanded", ConsensusField::q_star_islanded},
      {"s_rated", ConsensusField::s_rated},                 {"all", ConsensusField::all}};
  return names;
}

std::string to_string(ConsensusField f) {
  for (const auto& [name, field] : consensus_field_names())
    if (field == f) return name;
  throw std::logic_error("unnamed consensus field");
}

std::string to_string(AttackKind k) {
  switch (k) {
    case AttackKind::offset: return "offset";
    case AttackKind::scale: return "scale";
    case AttackKind::replay: return "replay";
    case AttackKind::freeze: return "freeze";
  }
  throw std::logic_error("unnamed attack kind");
}

double ConsensusData::*member_of(ConsensusField f) {
  switch (f) {
    case ConsensusField::omega_secondary: return &ConsensusData::omega_secondary_rad_s;
    case ConsensusField::q_ratio: return &ConsensusData::q_ratio;
    case ConsensusField::theta: return &ConsensusData::theta_rad;
    case ConsensusField::omega: return &ConsensusData::omega_rad_s;
    case ConsensusField::p_star_islanded: return &ConsensusData::p_star_islanded_w;
    case ConsensusField::q_star_islanded: return &ConsensusData::q_star_islanded_var;
    case ConsensusField::s_rated: return &ConsensusData::s_rated_va;
    case ConsensusField::all: break;
  }
  throw std::logic_error("`all` is not one member of ConsensusData");
}

namespace {

constexpr ConsensusField kEveryField[] = {ConsensusField::omega_secondary, ConsensusField::q_ratio,
                                          ConsensusField::theta,           ConsensusField::omega,
                                          ConsensusField::p_star_islanded, ConsensusField::q_star_islanded,
                                          ConsensusField::s_rated};

// The attacked field(s) of `to` taken from `from`; the sender id and relayed setpoints stay.
void copy_fields(const ConsensusData& from, ConsensusData& to, ConsensusField f) {
  if (f != ConsensusField::all) {
    to.*member_of(f) = from.*member_of(f);
    return;
  }
  for (ConsensusField each : kEveryField) to.*member_of(each) = from.*member_of(each);
}

}  // namespace

void ConsensusAttack::record(Nanoseconds t, const ConsensusData& genuine) {
  // A redone tick sends again at a time already recorded: its sample replaces that one.
  while (!recorded_.empty() && recorded_.back().t >= t) recorded_.pop_back();
  recorded_.push_back({t, genuine});
  // Freeze: of those before the window only the newest is ever played.
  if (params_.kind == AttackKind::freeze && recorded_.size() == 2 && recorded_[1].t < params_.at_ns)
    recorded_.erase(recorded_.begin());
}

namespace {

// The first recorded sample sent at or after t.
template <class Records>
auto first_at_or_after(const Records& r, Nanoseconds t) {
  return std::lower_bound(r.begin(), r.end(), t, [](const auto& x, Nanoseconds v) { return x.t < v; });
}

}  // namespace

const ConsensusData* ConsensusAttack::source_for(Nanoseconds t) const {
  if (recorded_.empty()) return nullptr;
  const auto window = first_at_or_after(recorded_, params_.at_ns);
  if (params_.kind == AttackKind::freeze)
    return window == recorded_.begin() ? &recorded_.front().sample : &std::prev(window)->sample;
  // Replay: the n-th of the window plays the n-th of the recording. An agent
  // restarted since has no recording from before: n is then its own sample.
  const auto n = first_at_or_after(recorded_, t) - window;
  return n < static_cast<std::ptrdiff_t>(recorded_.size()) ? &recorded_[static_cast<std::size_t>(n)].sample
                                                           : nullptr;
}

void ConsensusAttack::observe(Nanoseconds t, const ConsensusData& genuine) {
  switch (params_.kind) {
    case AttackKind::offset:
    case AttackKind::scale: return;
    case AttackKind::freeze:
      if (t < params_.at_ns || recorded_.empty() || recorded_.back().t >= t) record(t, genuine);
      return;
    case AttackKind::replay:
      if (t >= params_.replay_from_ns && t < params_.until_ns) record(t, genuine);
      return;
  }
}

void ConsensusAttack::falsify(Nanoseconds t, ConsensusData& sample) const {
  if (!active_at(t)) return;
  switch (params_.kind) {
    case AttackKind::offset: sample.*member_of(params_.field) += params_.value; return;
    case AttackKind::scale: sample.*member_of(params_.field) *= params_.value; return;
    case AttackKind::replay:
    case AttackKind::freeze:
      // Nothing recorded early enough (an agent restarted inside the window): the genuine sample.
      if (const ConsensusData* source = source_for(t)) copy_fields(*source, sample, params_.field);
      return;
  }
}

std::string ConsensusAttack::describe() const {
  char text[160] = "";
  switch (params_.kind) {
    case AttackKind::offset:
    case AttackKind::scale:
      std::snprintf(text, sizeof text, "falsify %s %s %g", to_string(params_.field).c_str(),
                    to_string(params_.kind).c_str(), params_.value);
      break;
    case AttackKind::replay:
      std::snprintf(text, sizeof text, "falsify %s replay from %g s", to_string(params_.field).c_str(),
                    to_seconds(params_.replay_from_ns));
      break;
    case AttackKind::freeze:
      std::snprintf(text, sizeof text, "falsify %s freeze", to_string(params_.field).c_str());
      break;
  }
  return text;
}

}  // namespace nmg::control
