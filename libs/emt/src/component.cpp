#include "nmg/emt/component.hpp"

#include <stdexcept>
#include <utility>

namespace nmg::emt {

Component::Component(std::string name) : name_(std::move(name)) {}
Component::~Component() = default;

void Component::request_restamp(RestampCause cause) {
  if (queue_ != nullptr) queue_->push(*this, cause);
}

void RestampQueue::reserve(std::size_t capacity) {
  items_.assign(capacity, nullptr);
  size_ = 0;
}

void RestampQueue::push(Component& c, RestampCause cause) {
  if (cause == RestampCause::topology_change) topology_change_ = true;
  if (c.restamp_pending_) return;
  // Capacity is the number of components, so this never reallocates in the time loop.
  if (size_ >= items_.size()) throw std::logic_error("RestampQueue overflow");
  c.restamp_pending_ = true;
  items_[size_++] = &c;
}

}  // namespace nmg::emt
