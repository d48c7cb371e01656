#pragma once
/// @file element_marks.hpp
/// A reusable membership set over element (or node) ids whose clear() costs
/// the size of the set, not of the mesh, so that a pass's work stays
/// proportional to the region it changes.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace pillow {

class Marks {
 public:
  bool contains(std::int32_t id) const { return id < static_cast<std::int32_t>(flag_.size()) && flag_[id]; }
  /// Insert id; returns true if it was not there.
  bool insert(std::int32_t id) {
    if (id >= static_cast<std::int32_t>(flag_.size()))
      flag_.resize(static_cast<std::size_t>(id) + 1 + flag_.size() / 2, 0);
    if (flag_[id]) return false;
    flag_[id] = 1;
    members_.push_back(id);
    return true;
  }
  const std::vector<std::int32_t>& members() const { return members_; }
  std::size_t size() const { return members_.size(); }
  void clear() {
    for (auto id : members_) flag_[id] = 0;
    members_.clear();
  }
  /// Members in increasing order (deterministic iteration).
  std::vector<std::int32_t> sorted() const {
    auto v = members_;
    std::sort(v.begin(), v.end());
    return v;
  }

 private:
  std::vector<std::uint8_t> flag_;
  std::vector<std::int32_t> members_;
};

}  // namespace pillow
