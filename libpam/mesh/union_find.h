// libpam/mesh — union-find (disjoint sets) with path halving and union by
// size: the near-linear grouping behind regions, co-regions and rib loops.
#pragma once

#include <cstdint>
#include <numeric>
#include <vector>

namespace pam {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n), size_(n, 1) {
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
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }
  // Dense labels 0..k-1 in order of first appearance of each set's element;
  // `count` receives k.
  std::vector<std::uint32_t> dense_labels(std::uint32_t& count) {
    const std::uint32_t none = UINT32_MAX;
    std::vector<std::uint32_t> root_label(parent_.size(), none), out(parent_.size());
    count = 0;
    for (std::uint32_t i = 0; i < parent_.size(); ++i) {
      std::uint32_t r = find(i);
      if (root_label[r] == none) root_label[r] = count++;
      out[i] = root_label[r];
    }
    return out;
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> size_;
};

}  // namespace pam
