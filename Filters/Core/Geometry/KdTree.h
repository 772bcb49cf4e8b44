// PointDetail core: a static k-d tree for nearest-neighbour queries in 2 or 3 dimensions.
//
// Built once over a point set (balanced by median splits, small leaves, points stored in tree
// order for cache locality); queries are const and may run concurrently.
#pragma once

#include "Parallel.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace pointdetail
{

template <int Dim>
class KdTree
{
public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  /// One query result: the index of a point in the set the tree was built on, and its squared
  /// distance to the query.
  struct Neighbor
  {
    std::int64_t Index;
    double SquaredDistance;
    std::int64_t Slot = -1; // where in the tree (ties between equal distances go by its position)
  };

  KdTree() = default;

  explicit KdTree(const std::vector<Point>& points) { this->Build(points); }

  /// Builds over all points.
  void Build(const std::vector<Point>& points)
  {
    std::vector<std::int64_t> ids(points.size());
    std::iota(ids.begin(), ids.end(), 0);
    this->Build(points, ids);
  }

  /// Builds over the subset `ids` of `points`; results report indices into `points`.
  void Build(const std::vector<Point>& points, std::vector<std::int64_t> ids)
  {
    this->Ids = std::move(ids);
    this->Nodes.clear();
    this->Sorted.clear();
    if (this->Ids.empty())
    {
      return;
    }
    // the points and their ids side by side while the splits reorder them (no indirection)
    std::vector<Entry> entries(this->Ids.size());
    for (std::size_t i = 0; i < entries.size(); ++i)
    {
      entries[i] = { points[static_cast<std::size_t>(this->Ids[i])], this->Ids[i] };
    }
    const std::int64_t n = static_cast<std::int64_t>(entries.size());
    this->Nodes.assign(static_cast<std::size_t>(NodeCount(n)), Node{ 0, 0 });
    // the top levels here, then the subtrees below them over the threads: each subtree's nodes
    // have their places already (NodeCount), so the tree is the same however it is built
    std::vector<std::array<std::int64_t, 3>> below;              // begin, end, node
    this->BuildTop(entries, 0, n, 0, n >= 65536 ? 3 : 0, below); // (threads for large trees)
    ParallelFor(
      0, below.size(),
      [&](std::size_t first, std::size_t last) {
        for (std::size_t b = first; b < last; ++b)
        {
          this->BuildNode(entries, below[b][0], below[b][1], below[b][2]);
        }
      },
      1);
    this->Sorted.resize(entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i)
    {
      this->Sorted[i] = entries[i].Where;
      this->Ids[i] = entries[i].Id;
    }
  }

  std::size_t Size() const { return this->Ids.size(); }

  /// The k nearest points to q, nearest first (fewer when the tree holds fewer); among equally
  /// near points the lower by position (x, then y...) comes first and is kept, so the result
  /// does not depend on the order the points were given in.
  void KNearest(const Point& q, std::size_t k, std::vector<Neighbor>& result) const
  {
    result.clear();
    if (this->Ids.empty() || k == 0)
    {
      return;
    }
    result.reserve(k);
    double worst = std::numeric_limits<double>::infinity();
    this->SearchKNearest(0, q, k, result, worst);
  }

  /// The nearest point to q (the lowest by position among equally near ones), or Index -1 when
  /// the tree is empty.
  Neighbor Nearest(const Point& q) const
  {
    Neighbor best{ -1, std::numeric_limits<double>::infinity() };
    if (!this->Ids.empty())
    {
      this->SearchNearest(0, q, best);
    }
    return best;
  }

  /// All points within `radius` of q, unordered.
  void Radius(const Point& q, double radius, std::vector<Neighbor>& result) const
  {
    result.clear();
    if (!this->Ids.empty())
    {
      this->SearchRadius(0, q, radius * radius, result);
    }
  }

private:
  static constexpr std::int64_t LeafSize = 12;

  static bool Before(const Point& a, const Point& b)
  {
    return std::lexicographical_compare(a.data(), a.data() + Dim, b.data(), b.data() + Dim);
  }
  bool Nearer(const Neighbor& a, const Neighbor& b) const
  {
    return a.SquaredDistance != b.SquaredDistance
      ? a.SquaredDistance < b.SquaredDistance
      : Before(this->Sorted[static_cast<std::size_t>(a.Slot)],
          this->Sorted[static_cast<std::size_t>(b.Slot)]);
  }

  struct Node
  {
    std::int64_t Begin;
    std::int64_t End;
    std::int64_t Left = -1; // children; -1 for a leaf
    std::int64_t Right = -1;
    int Axis = 0;
    double Split = 0.0;
  };

  struct Entry
  {
    Point Where;
    std::int64_t Id;
  };

  // the nodes of a subtree over n points: a leaf, or one and its halves'
  static std::int64_t NodeCount(std::int64_t n)
  {
    return n <= LeafSize ? 1 : 1 + NodeCount(n / 2) + NodeCount(n - n / 2);
  }

  // Splits node `index` over [begin, end) at its median along the box's longest axis, its
  // children at index + 1 and after the left subtree's nodes; false for a leaf.
  bool Split(std::vector<Entry>& entries, std::int64_t begin, std::int64_t end, std::int64_t index)
  {
    Node& node = this->Nodes[static_cast<std::size_t>(index)];
    node.Begin = begin;
    node.End = end;
    if (end - begin <= LeafSize)
    {
      return false;
    }
    Point lo = Point::Constant(std::numeric_limits<double>::infinity());
    Point hi = -lo;
    for (std::int64_t i = begin; i < end; ++i)
    {
      lo = lo.cwiseMin(entries[static_cast<std::size_t>(i)].Where);
      hi = hi.cwiseMax(entries[static_cast<std::size_t>(i)].Where);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const std::int64_t mid = begin + (end - begin) / 2;
    std::nth_element(entries.begin() + begin, entries.begin() + mid, entries.begin() + end,
      [axis](const Entry& a, const Entry& b) { return a.Where[axis] < b.Where[axis]; });
    node.Axis = axis;
    node.Split = entries[static_cast<std::size_t>(mid)].Where[axis];
    node.Left = index + 1;
    node.Right = index + 1 + NodeCount(mid - begin);
    return true;
  }

  void BuildNode(
    std::vector<Entry>& entries, std::int64_t begin, std::int64_t end, std::int64_t index)
  {
    if (this->Split(entries, begin, end, index))
    {
      const std::int64_t mid = begin + (end - begin) / 2;
      const Node& node = this->Nodes[static_cast<std::size_t>(index)];
      this->BuildNode(entries, begin, mid, node.Left);
      this->BuildNode(entries, mid, end, node.Right);
    }
  }

  // The first `levels` levels, leaving the subtrees below them in `below`.
  void BuildTop(std::vector<Entry>& entries, std::int64_t begin, std::int64_t end,
    std::int64_t index, int levels, std::vector<std::array<std::int64_t, 3>>& below)
  {
    if (levels == 0)
    {
      below.push_back({ begin, end, index });
      return;
    }
    if (this->Split(entries, begin, end, index))
    {
      const std::int64_t mid = begin + (end - begin) / 2;
      const Node& node = this->Nodes[static_cast<std::size_t>(index)];
      this->BuildTop(entries, begin, mid, node.Left, levels - 1, below);
      this->BuildTop(entries, mid, end, node.Right, levels - 1, below);
    }
  }

  void SearchKNearest(std::int64_t nodeIndex, const Point& q, std::size_t k,
    std::vector<Neighbor>& result, double& worst) const
  {
    const Node& node = this->Nodes[static_cast<std::size_t>(nodeIndex)];
    if (node.Left < 0)
    {
      for (std::int64_t i = node.Begin; i < node.End; ++i)
      {
        const Point& p = this->Sorted[static_cast<std::size_t>(i)];
        const double d2 = (p - q).squaredNorm();
        if (result.size() < k || d2 < worst ||
          (d2 == worst && Before(p, this->Sorted[static_cast<std::size_t>(result.back().Slot)])))
        {
          // insertion into the sorted result (after its equals; k is small): the farthest
          // gives way when it is full
          const Neighbor n{ this->Ids[static_cast<std::size_t>(i)], d2, i };
          std::size_t at = result.size();
          if (at < k)
          {
            result.push_back(n);
          }
          else
          {
            --at;
          }
          for (; at > 0 && Nearer(n, result[at - 1]); --at)
          {
            result[at] = result[at - 1];
          }
          result[at] = n;
          if (result.size() == k)
          {
            worst = result.back().SquaredDistance;
          }
        }
      }
      return;
    }
    const double delta = q[node.Axis] - node.Split;
    const std::int64_t nearSide = delta < 0 ? node.Left : node.Right;
    const std::int64_t farSide = delta < 0 ? node.Right : node.Left;
    this->SearchKNearest(nearSide, q, k, result, worst);
    if (result.size() < k || delta * delta <= worst)
    {
      this->SearchKNearest(farSide, q, k, result, worst);
    }
  }

  void SearchNearest(std::int64_t nodeIndex, const Point& q, Neighbor& best) const
  {
    const Node& node = this->Nodes[static_cast<std::size_t>(nodeIndex)];
    if (node.Left < 0)
    {
      for (std::int64_t i = node.Begin; i < node.End; ++i)
      {
        const Point& p = this->Sorted[static_cast<std::size_t>(i)];
        const double d2 = (p - q).squaredNorm();
        if (d2 < best.SquaredDistance ||
          (d2 == best.SquaredDistance &&
            Before(p, this->Sorted[static_cast<std::size_t>(best.Slot)])))
        {
          best = Neighbor{ this->Ids[static_cast<std::size_t>(i)], d2, i };
        }
      }
      return;
    }
    const double delta = q[node.Axis] - node.Split;
    this->SearchNearest(delta < 0 ? node.Left : node.Right, q, best);
    if (delta * delta <= best.SquaredDistance)
    {
      this->SearchNearest(delta < 0 ? node.Right : node.Left, q, best);
    }
  }

  void SearchRadius(
    std::int64_t nodeIndex, const Point& q, double r2, std::vector<Neighbor>& result) const
  {
    const Node& node = this->Nodes[static_cast<std::size_t>(nodeIndex)];
    if (node.Left < 0)
    {
      for (std::int64_t i = node.Begin; i < node.End; ++i)
      {
        const double d2 = (this->Sorted[static_cast<std::size_t>(i)] - q).squaredNorm();
        if (d2 <= r2)
        {
          result.push_back(Neighbor{ this->Ids[static_cast<std::size_t>(i)], d2, i });
        }
      }
      return;
    }
    const double delta = q[node.Axis] - node.Split;
    this->SearchRadius(delta < 0 ? node.Left : node.Right, q, r2, result);
    if (delta * delta <= r2)
    {
      this->SearchRadius(delta < 0 ? node.Right : node.Left, q, r2, result);
    }
  }

  std::vector<std::int64_t> Ids; // tree order -> point index
  std::vector<Point> Sorted;     // points in tree order
  std::vector<Node> Nodes;
};

using KdTree2 = KdTree<2>;
using KdTree3 = KdTree<3>;

} // namespace pointdetail
