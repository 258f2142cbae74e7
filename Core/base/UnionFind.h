// Disjoint sets with path halving and union by size: connected components of meshes
// (tets through faces, triangles through edges, vertices closer than a tolerance).
#pragma once

#include <numeric>
#include <vector>

namespace pillow
{

class UnionFind
{
public:
  explicit UnionFind(int n) : parent_(n), size_(n, 1) { std::iota(parent_.begin(), parent_.end(), 0); }

  int find(int i)
  {
    while (parent_[i] != i)
      i = parent_[i] = parent_[parent_[i]];
    return i;
  }

  /// Joins the sets of a and b; true when they were different sets.
  bool unite(int a, int b)
  {
    a = find(a);
    b = find(b);
    if (a == b)
      return false;
    if (size_[a] < size_[b])
      std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
    return true;
  }

  /// Representative-free labels 0..count-1 (in order of first appearance), and the count.
  std::vector<int> labels(int& count)
  {
    std::vector<int> label(parent_.size(), -1), out(parent_.size());
    count = 0;
    for (int i = 0; i < static_cast<int>(parent_.size()); ++i)
    {
      const int r = find(i);
      if (label[r] < 0)
        label[r] = count++;
      out[i] = label[r];
    }
    return out;
  }

private:
  std::vector<int> parent_;
  std::vector<int> size_;
};

} // namespace pillow
