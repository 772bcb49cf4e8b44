#include "BoundaryLoopRefinement.h"

#include "PatchPlanarMap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pointdetail::patch
{

void LoopRefinement::Split(
  LocalIndex a, LocalIndex b, std::vector<LocalIndex>& out, int depth) const
{
  if (depth > 64)
  {
    return;
  }
  const std::size_t ai = static_cast<std::size_t>(a);
  const std::size_t bi = static_cast<std::size_t>(b);
  const double local = 0.5 * (this->Hood.Spacing[ai] + this->Hood.Spacing[bi]);
  const bool longStep = (this->Hood.Points[ai] - this->Hood.Points[bi]).norm() > 1.5 * local;
  const Vector2& ua = this->Tangent[ai];
  const Vector2& ub = this->Tangent[bi];
  const double angleA = std::atan2(ua.y(), ua.x());
  const double sector = Wrap(std::atan2(ub.y(), ub.x()) - angleA);
  const Vector2 chord = ub - ua;
  const double chordLength = chord.norm();
  if (!(sector > 0) || !(chordLength > 0))
  {
    return;
  }
  const std::size_t count = this->ByAngle.size();
  std::size_t index =
    static_cast<std::size_t>(std::upper_bound(this->ByAngle.begin(), this->ByAngle.end(),
                               std::make_pair(angleA, std::numeric_limits<LocalIndex>::max())) -
      this->ByAngle.begin());
  LocalIndex outermost = -1;
  double outermostDistance = 1e-12 * chordLength;
  LocalIndex middle = -1;
  double middleOffset = std::numeric_limits<double>::infinity();
  for (std::size_t visited = 0; visited < count; ++visited, ++index)
  {
    const auto& [angle, c] = this->ByAngle[index % count];
    const double offset = Wrap(angle - angleA);
    if (offset >= sector)
    {
      break;
    }
    if (!(offset > 0) || c == a || c == b || !this->InPatch[static_cast<std::size_t>(c)])
    {
      continue;
    }
    const Vector2 d = this->Tangent[static_cast<std::size_t>(c)] - ua;
    // the centre is on the left of a -> b: outside is on the right
    const double outside = -Cross(chord, d) / chordLength;
    if (outside > outermostDistance)
    {
      outermostDistance = outside;
      outermost = c;
    }
    const double t = d.dot(chord) / (chordLength * chordLength);
    if (longStep && t > 0 && t < 1 && std::abs(outside) <= local &&
      std::abs(t - 0.5) < middleOffset)
    {
      middleOffset = std::abs(t - 0.5);
      middle = c;
    }
  }
  const LocalIndex best = outermost >= 0 ? outermost : middle;
  if (best < 0)
  {
    return;
  }
  this->Split(a, best, out, depth + 1);
  out.push_back(best);
  this->Split(best, b, out, depth + 1);
}

double LoopRefinement::Wrap(double angle)
{
  const double wrapped = std::fmod(angle, 2.0 * Pi);
  return wrapped < 0 ? wrapped + 2.0 * Pi : wrapped;
}

} // namespace pointdetail::patch
