// libpam/mesh — union-find (disjoint sets) with path halving, where the root
// of every set is its smallest element: the near-linear grouping behind
// regions, co-regions and rib loops. Smallest-element roots let dense_labels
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
  // receives k. O(n α(n)).
  std::vector<std::uint32_t> dense_labels(std::uint32_t& count) {
    std::vector<std::uint32_t> out(parent_.size());
    count = 0;
    for (std::uint32_t i = 0; i < parent_.size(); ++i) {
      const std::uint32_t r = find(i);  // r <= i, so out[r] is already set
      out[i] = (r == i) ? count++ : out[r];
    }
    return out;
  }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace pam
