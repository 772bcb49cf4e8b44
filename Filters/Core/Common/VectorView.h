// PointDetail core: a read-only view of n vectors of N doubles stored one after another, as a
// Points2/Points3 holds them and as a VTK double array of N components does, so that the
// algorithms read either without a copy.
#pragma once

#include "Types.h"

#include <cstddef>
#include <vector>

namespace pointdetail
{

template <int N>
class VectorView
{
public:
  using Vector = Eigen::Matrix<double, N, 1>;

  VectorView() = default;
  /// `data` holds `count` vectors of N doubles
  VectorView(const double* data, std::size_t count)
    : Data(data)
    , Count(count)
  {
  }
  VectorView(const std::vector<Vector>& values)
    : Data(values.empty() ? nullptr : values.data()->data())
    , Count(values.size())
  {
  }
  // the view would outlive a temporary
  VectorView(std::vector<Vector>&&) = delete;

  Eigen::Map<const Vector> operator[](std::size_t i) const
  {
    return Eigen::Map<const Vector>(this->Data + N * i);
  }
  std::size_t size() const { return this->Count; }
  bool empty() const { return this->Count == 0; }

private:
  const double* Data = nullptr;
  std::size_t Count = 0;
};

using PointsView2 = VectorView<2>;
using PointsView3 = VectorView<3>;

} // namespace pointdetail
