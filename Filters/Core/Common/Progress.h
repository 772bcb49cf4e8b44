// PointDetail core: progress reporting for long computations.
#pragma once

#include <functional>

namespace pointdetail
{

/// Called with a fraction in [0, 1]. May throw Cancelled to stop the computation.
using ProgressFunction = std::function<void(double)>;

/// Maps the progress of one step onto a sub-range [begin, end] of the caller's progress.
class ProgressRange
{
public:
  ProgressRange(const ProgressFunction& parent, double begin, double end)
    : Parent(parent)
    , Begin(begin)
    , End(end)
  {
  }

  void operator()(double fraction) const
  {
    if (this->Parent)
    {
      this->Parent(this->Begin + (this->End - this->Begin) * fraction);
    }
  }

  ProgressFunction AsFunction() const
  {
    return [*this](double fraction) { (*this)(fraction); };
  }

private:
  ProgressFunction Parent;
  double Begin;
  double End;
};

} // namespace pointdetail
