#include "BoundaryLoopRepair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

namespace pointdetail::patch
{

namespace
{

// A patch point must lie this far (in step lengths) outside a step to count as outside: nearer,
// the triangle it makes with the step is too flat for its orientation to mean anything.
constexpr double OutsideTolerance = 0.01;
// Bounds the passes over the loop and the insertions into one step (pathological rims).
constexpr int MaximumPasses = 8;
constexpr int MaximumInsertionsPerStep = 32;
// A step with more patch points outside it than this, or more than inside, is no
// boundary of the patch in its own tangent plane (a bridge over a notch, a fold of the surface):
// its local frame says nothing about where the patch is, so it is left alone.
constexpr int MaximumOutsidePerStep = 3;
// The widest notch of the loop (in point spacings) filled when nothing unselected lies in it:
// no wider than a gap between samples, so that the loop never bridges empty space.
constexpr double NotchWidthInSpacings = 2.0;

Vector3 Flat(const Vector3& d, const Vector3& n)
{
  return d - d.dot(n) * n;
}

class Repair
{
public:
  Repair(const Neighborhood& hood, const Points3& normals, std::vector<LocalIndex>& loop,
    std::vector<char>& inPatch)
    : Hood(hood)
    , Normals(normals)
    , Loop(loop)
    , InPatch(inPatch)
    , OnLoop(hood.ActiveCount, 0)
  {
    for (const LocalIndex v : loop)
    {
      this->OnLoop[static_cast<std::size_t>(v)] = 1;
    }
  }

  void RemoveZigzags();
  void FillShallowNotches();
  void TakeInPointsOutside();

  LoopRepairReport Report;

private:
  const Vector3& P(LocalIndex v) const { return this->Hood.Points[static_cast<std::size_t>(v)]; }
  const Vector3& N(LocalIndex v) const { return this->Normals[static_cast<std::size_t>(v)]; }
  LocalIndex At(std::ptrdiff_t position) const
  {
    const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(this->Loop.size());
    return this->Loop[static_cast<std::size_t>(((position % size) + size) % size)];
  }

  // Signed turn at v from p -> v to v -> q in v's tangent plane: positive to the left, the
  // interior's side of a counter-clockwise loop.
  double Turn(LocalIndex p, LocalIndex v, LocalIndex q) const
  {
    const Vector3& n = this->N(v);
    const Vector3 d1 = Flat(this->P(v) - this->P(p), n);
    const Vector3 d2 = Flat(this->P(q) - this->P(v), n);
    return std::atan2(n.dot(d1.cross(d2)), d1.dot(d2));
  }

  double Distance(LocalIndex a, LocalIndex b) const { return (this->P(a) - this->P(b)).norm(); }

  bool DoublesBack(std::ptrdiff_t position) const;
  bool Reorder(std::ptrdiff_t position);
  void Erase(std::ptrdiff_t position);
  bool RepairStep(std::size_t position);
  bool NotchIsEmpty(LocalIndex p, LocalIndex v, LocalIndex q) const;

  const Neighborhood& Hood;
  const Points3& Normals;
  std::vector<LocalIndex>& Loop;
  std::vector<char>& InPatch;
  std::vector<char> OnLoop;
};

bool Repair::DoublesBack(std::ptrdiff_t position) const
{
  const LocalIndex p = this->At(position - 1);
  const LocalIndex v = this->At(position);
  const LocalIndex q = this->At(position + 1);
  if (std::abs(this->Turn(p, v, q)) > LoopDoublesBack)
  {
    return true;
  }
  // the neighbours closer to each other than to v: v is visited out of order between them
  const double pq = this->Distance(p, q);
  return pq < this->Distance(p, v) && pq < this->Distance(v, q);
}

// Puts the three points around `position` in the order that makes the loop shortest, when
// that order has no sharp turn in the window and no step longer than the window had.
bool Repair::Reorder(std::ptrdiff_t position)
{
  std::array<LocalIndex, 5> window;
  for (std::ptrdiff_t k = 0; k < 5; ++k)
  {
    window[static_cast<std::size_t>(k)] = this->At(position - 2 + k);
  }
  auto measure = [&](const std::array<LocalIndex, 5>& w, double& length, double& longest) {
    length = 0.0;
    longest = 0.0;
    for (std::size_t k = 0; k + 1 < w.size(); ++k)
    {
      const double step = this->Distance(w[k], w[k + 1]);
      length += step;
      longest = std::max(longest, step);
    }
  };
  double length = 0.0;
  double longest = 0.0;
  measure(window, length, longest);
  std::array<LocalIndex, 3> middle{ window[1], window[2], window[3] };
  std::sort(middle.begin(), middle.end());
  std::array<LocalIndex, 5> best = window;
  double bestLength = length * (1.0 - 1e-9);
  bool found = false;
  do
  {
    const std::array<LocalIndex, 5> trial{ window[0], middle[0], middle[1], middle[2], window[4] };
    double trialLength = 0.0;
    double trialLongest = 0.0;
    measure(trial, trialLength, trialLongest);
    if (trialLength >= bestLength || trialLongest > longest)
    {
      continue;
    }
    bool smooth = true;
    for (std::size_t k = 1; k + 1 < trial.size() && smooth; ++k)
    {
      smooth = std::abs(this->Turn(trial[k - 1], trial[k], trial[k + 1])) <= LoopDoublesBack;
    }
    if (smooth)
    {
      best = trial;
      bestLength = trialLength;
      found = true;
    }
  } while (std::next_permutation(middle.begin(), middle.end()));
  if (!found)
  {
    return false;
  }
  const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(this->Loop.size());
  for (std::ptrdiff_t k = 1; k < 4; ++k)
  {
    this->Loop[static_cast<std::size_t>((((position - 2 + k) % size) + size) % size)] =
      best[static_cast<std::size_t>(k)];
  }
  return true;
}

void Repair::Erase(std::ptrdiff_t position)
{
  const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(this->Loop.size());
  const std::size_t at = static_cast<std::size_t>(((position % size) + size) % size);
  this->OnLoop[static_cast<std::size_t>(this->Loop[at])] = 0;
  this->Loop.erase(this->Loop.begin() + static_cast<std::ptrdiff_t>(at));
}

void Repair::RemoveZigzags()
{
  for (int pass = 0; pass < MaximumPasses; ++pass)
  {
    bool changed = false;
    for (std::ptrdiff_t position = 0;
         position < static_cast<std::ptrdiff_t>(this->Loop.size()) && this->Loop.size() >= 6;
         ++position)
    {
      if (!this->DoublesBack(position))
      {
        continue;
      }
      if (this->Reorder(position))
      {
        ++this->Report.Reordered;
        changed = true;
        continue;
      }
      const LocalIndex p = this->At(position - 1);
      const LocalIndex v = this->At(position);
      const LocalIndex q = this->At(position + 1);
      const double turn = this->Turn(p, v, q);
      // only a real double-back, and only when the step that bridges v stays short
      if (std::abs(turn) <= LoopDoublesBack ||
        this->Distance(p, q) > std::max(this->Distance(p, v), this->Distance(v, q)))
      {
        continue;
      }
      this->Erase(position);
      if (turn > 0)
      {
        // v stuck out: outside the bridging step, so it leaves the patch
        this->InPatch[static_cast<std::size_t>(v)] = 0;
        ++this->Report.Dropped;
      }
      else
      {
        // v poked inwards: inside the bridging step, an interior point now
        ++this->Report.Demoted;
      }
      --position; // look at p again, whose next point changed
      changed = true;
    }
    if (!changed)
    {
      break;
    }
  }
}

// Whether no unselected point lies in the triangle (p, v, q) seen in v's tangent plane, where
// the loop dips in at v.
bool Repair::NotchIsEmpty(LocalIndex p, LocalIndex v, LocalIndex q) const
{
  const Vector3& n = this->N(v);
  const Vector3 center = (this->P(p) + this->P(q) + this->P(v)) / 3.0;
  const double reach = std::max(
    { (this->P(p) - center).norm(), (this->P(q) - center).norm(), (this->P(v) - center).norm() });
  std::vector<KdTree3::Neighbor> near;
  this->Hood.Tree.Radius(center, reach, near);
  const Vector3 vp = Flat(this->P(p) - this->P(v), n);
  const Vector3 vq = Flat(this->P(q) - this->P(v), n);
  const Vector3 pq = Flat(this->P(q) - this->P(p), n);
  for (const auto& candidate : near)
  {
    const std::size_t x = static_cast<std::size_t>(candidate.Index);
    if (x < this->Hood.ActiveCount && this->InPatch[x])
    {
      continue;
    }
    const Vector3 vx = Flat(this->Hood.Points[x] - this->P(v), n);
    const Vector3 px = Flat(this->Hood.Points[x] - this->P(p), n);
    // p, v, q turn right at v: the notch is the triangle (p, q, v), counter-clockwise
    if (n.dot(pq.cross(px)) > 0 && n.dot((-vq).cross(Vector3(vx - vq))) > 0 &&
      n.dot(vp.cross(vx)) > 0)
    {
      return false;
    }
  }
  return true;
}

void Repair::FillShallowNotches()
{
  for (std::ptrdiff_t position = 0;
       position < static_cast<std::ptrdiff_t>(this->Loop.size()) && this->Loop.size() >= 6;
       ++position)
  {
    const LocalIndex p = this->At(position - 1);
    const LocalIndex v = this->At(position);
    const LocalIndex q = this->At(position + 1);
    const double local = 0.5 *
      (this->Hood.Spacing[static_cast<std::size_t>(p)] +
        this->Hood.Spacing[static_cast<std::size_t>(q)]);
    // a right turn (the loop dips into the patch at v) over a gap the sampling could leave
    if (this->Turn(p, v, q) < 0 && this->Distance(p, q) <= NotchWidthInSpacings * local &&
      this->NotchIsEmpty(p, v, q))
    {
      this->Erase(position);
      ++this->Report.Demoted;
      position = std::max<std::ptrdiff_t>(position - 2, -1); // p may dip now
    }
  }
}

// Takes into the step at `position`, or drops, the patch point farthest outside it; returns
// whether there was one.
bool Repair::RepairStep(std::size_t position)
{
  const std::size_t size = this->Loop.size();
  const LocalIndex a = this->Loop[position];
  const LocalIndex b = this->Loop[(position + 1) % size];
  Vector3 n = this->N(a) + this->N(b);
  if (!(n.norm() > 0))
  {
    return false;
  }
  n.normalize();
  const Vector3 chord = Flat(this->P(b) - this->P(a), n);
  const double length = chord.norm();
  const double step = this->Distance(a, b);
  if (!(length > 0))
  {
    return false;
  }
  const Vector3 along = chord / length;
  const Vector3 outwards = along.cross(n); // the interior is on the left, n.cross(along)
  std::vector<KdTree3::Neighbor> near;
  this->Hood.Tree.Radius(0.5 * (this->P(a) + this->P(b)), 1.6 * length, near);
  // in the step's frame, with a at the origin: (along, outwards) over the step's length
  auto flat = [&](std::size_t x, double& height) {
    const Vector3 d = this->Hood.Points[x] - this->P(a);
    height = d.dot(n) / length;
    return Vector2(d.dot(along) / length, d.dot(outwards) / length);
  };
  std::vector<Vector2> blockers; // unselected surface on the outer side, near the chord
  std::vector<std::pair<Vector2, LocalIndex>> outside;
  int inside = 0;
  int outsideCount = 0;
  for (const auto& candidate : near)
  {
    const std::size_t x = static_cast<std::size_t>(candidate.Index);
    double height = 0.0;
    const Vector2 u = flat(x, height);
    if (std::abs(height) > 1.0)
    {
      continue;
    }
    // patch points off the loop within a step's length of its middle, on either side
    const bool counted = x < this->Hood.ActiveCount && this->InPatch[x] && !this->OnLoop[x] &&
      (u - Vector2(0.5, 0.0)).squaredNorm() < 1.0;
    if (!(u.y() > 0))
    {
      inside += counted && u.y() < -OutsideTolerance;
      continue;
    }
    outsideCount += counted && u.y() > OutsideTolerance;
    if (x >= this->Hood.ActiveCount || !this->InPatch[x])
    {
      blockers.push_back(u);
    }
    else if (!this->OnLoop[x] && this->Normals[x].dot(n) > 0 && u.x() > 0 && u.x() < 1 &&
      u.y() > OutsideTolerance && u.y() <= 1.0)
    {
      outside.emplace_back(u, static_cast<LocalIndex>(x));
    }
  }
  // a point with unselected surface between it and the chord is across a notch, not outside
  auto acrossANotch = [&](const Vector2& u) {
    for (const Vector2& y : blockers)
    {
      // inside the triangle (0,0), (1,0), u: left of 0 -> 1 (y.y() > 0), of 1 -> u, of u -> 0
      const Vector2 e = u - Vector2(1.0, 0.0);
      const Vector2 f = y - Vector2(1.0, 0.0);
      if (e.x() * f.y() - e.y() * f.x() > 0 && u.x() * y.y() - u.y() * y.x() < 0)
      {
        return true;
      }
    }
    return false;
  };
  if (outsideCount > MaximumOutsidePerStep || (outsideCount > 1 && outsideCount > inside))
  {
    return false;
  }
  LocalIndex farthest = -1;
  double farthestDistance = 0.0;
  for (const auto& [u, x] : outside)
  {
    if (u.y() > farthestDistance && !acrossANotch(u))
    {
      farthest = x;
      farthestDistance = u.y();
    }
  }
  if (farthest < 0)
  {
    return false;
  }
  const LocalIndex before = this->Loop[(position + size - 1) % size];
  const LocalIndex after = this->Loop[(position + 2) % size];
  const bool fits = this->Distance(a, farthest) <= step && this->Distance(farthest, b) <= step &&
    std::abs(this->Turn(before, a, farthest)) <= LoopDoublesBack &&
    std::abs(this->Turn(a, farthest, b)) <= LoopDoublesBack &&
    std::abs(this->Turn(farthest, b, after)) <= LoopDoublesBack;
  if (fits)
  {
    this->Loop.insert(this->Loop.begin() + static_cast<std::ptrdiff_t>(position + 1), farthest);
    this->OnLoop[static_cast<std::size_t>(farthest)] = 1;
    ++this->Report.Inserted;
  }
  else
  {
    this->InPatch[static_cast<std::size_t>(farthest)] = 0;
    ++this->Report.Dropped;
  }
  return true;
}

void Repair::TakeInPointsOutside()
{
  for (std::size_t position = 0; position < this->Loop.size(); ++position)
  {
    // an insertion splits the step: its first half is looked at again, then its second
    for (int repaired = 0; repaired < MaximumInsertionsPerStep && this->RepairStep(position);
         ++repaired)
    {
    }
  }
}

} // namespace

LoopRepairReport RepairBoundaryLoop(const Neighborhood& hood, const Points3& normals,
  std::vector<LocalIndex>& loop, std::vector<char>& inPatch, bool fillDips)
{
  if (loop.size() < 6)
  {
    return {};
  }
  Repair repair(hood, normals, loop, inPatch);
  repair.RemoveZigzags();
  if (fillDips)
  {
    repair.FillShallowNotches();
  }
  repair.TakeInPointsOutside();
  return repair.Report;
}

} // namespace pointdetail::patch
