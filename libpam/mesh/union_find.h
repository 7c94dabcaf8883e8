// libpam/mesh — union-find (disjoint sets) with path halving, where the root
// of every set is its smallest element: the near-linear grouping behind
// regions, co-regions and rib loops. Smallest-element roots let take_dense_labels
// number the sets in one sequential pass with no root-to-label table.
#pragma once

#include <cstdint>
#include <numeric>
#include <vector>

namespace pam {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b) parent_[b] = a;
    else parent_[a] = b;
  }
  // Dense labels 0..k-1 in order of each set's smallest element; `count`
  // receives k. Consumes the union-find: the labels are written over its own
  // array (no second allocation), so call it last. O(n α(n)).
  std::vector<std::uint32_t> take_dense_labels(std::uint32_t& count) {
    // Ascending, every smaller element already points at its root (the
    // smallest of its set), so one step compresses each element fully.
    for (std::uint32_t i = 0; i < parent_.size(); ++i) parent_[i] = parent_[parent_[i]];
    count = 0;
    for (std::uint32_t i = 0; i < parent_.size(); ++i) {
      const std::uint32_t r = parent_[i];
      // A root gets the next label; others copy their root's, written
      // earlier (roots are smaller than their members).
      parent_[i] = (r == i) ? count++ : parent_[r];
    }
    return std::move(parent_);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace pam
