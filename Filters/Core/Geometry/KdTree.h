// PointDetail core: a static k-d tree for nearest-neighbour queries in 2 or 3 dimensions.
//
// Built once over a point set (balanced by median splits, small leaves, points stored in tree
// order for cache locality); queries are const and may run concurrently.
#pragma once

#include <Eigen/Core>

#include <algorithm>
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
    Point Where = Point::Zero(); // (ties between equal distances go by position)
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
    this->Nodes.reserve(2 * this->Ids.size() / LeafSize + 2);
    this->BuildNode(points, 0, static_cast<std::int64_t>(this->Ids.size()));
    this->Sorted.resize(this->Ids.size());
    for (std::size_t i = 0; i < this->Ids.size(); ++i)
    {
      this->Sorted[i] = points[static_cast<std::size_t>(this->Ids[i])];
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
  static bool Nearer(const Neighbor& a, const Neighbor& b)
  {
    return a.SquaredDistance != b.SquaredDistance ? a.SquaredDistance < b.SquaredDistance
                                                  : Before(a.Where, b.Where);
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

  std::int64_t BuildNode(const std::vector<Point>& points, std::int64_t begin, std::int64_t end)
  {
    const std::int64_t index = static_cast<std::int64_t>(this->Nodes.size());
    this->Nodes.push_back(Node{ begin, end });
    if (end - begin <= LeafSize)
    {
      return index;
    }
    Point lo = Point::Constant(std::numeric_limits<double>::infinity());
    Point hi = -lo;
    for (std::int64_t i = begin; i < end; ++i)
    {
      const Point& p = points[static_cast<std::size_t>(this->Ids[static_cast<std::size_t>(i)])];
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const std::int64_t mid = begin + (end - begin) / 2;
    std::nth_element(this->Ids.begin() + begin, this->Ids.begin() + mid, this->Ids.begin() + end,
      [&](std::int64_t a, std::int64_t b) {
        return points[static_cast<std::size_t>(a)][axis] <
          points[static_cast<std::size_t>(b)][axis];
      });
    const double split =
      points[static_cast<std::size_t>(this->Ids[static_cast<std::size_t>(mid)])][axis];
    const std::int64_t left = this->BuildNode(points, begin, mid);
    const std::int64_t right = this->BuildNode(points, mid, end);
    Node& node = this->Nodes[static_cast<std::size_t>(index)];
    node.Left = left;
    node.Right = right;
    node.Axis = axis;
    node.Split = split;
    return index;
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
        if (result.size() < k || d2 < worst || (d2 == worst && Before(p, result.back().Where)))
        {
          // insertion into the sorted result; k is small
          Neighbor n{ this->Ids[static_cast<std::size_t>(i)], d2, p };
          auto at = std::upper_bound(result.begin(), result.end(), n, Nearer);
          if (result.size() == k)
          {
            result.pop_back();
          }
          result.insert(at, n);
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
        if (d2 < best.SquaredDistance || (d2 == best.SquaredDistance && Before(p, best.Where)))
        {
          best = Neighbor{ this->Ids[static_cast<std::size_t>(i)], d2, p };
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
          result.push_back(Neighbor{ this->Ids[static_cast<std::size_t>(i)], d2 });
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
