#include "CoincidentPoints.h"

#include <algorithm>

namespace pointdetail
{

std::vector<Index> FirstAtSamePosition(const Points3& points)
{
  std::vector<Index> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    order[i] = static_cast<Index>(i);
  }
  auto less = [&](Index a, Index b) {
    const Vector3& p = points[a];
    const Vector3& q = points[b];
    return p.x() != q.x()
      ? p.x() < q.x()
      : (p.y() != q.y() ? p.y() < q.y() : (p.z() != q.z() ? p.z() < q.z() : a < b));
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<Index> first(points.size());
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    first[order[k]] =
      (k > 0 && points[order[k]] == points[order[k - 1]]) ? first[order[k - 1]] : order[k];
  }
  return first;
}

} // namespace pointdetail
