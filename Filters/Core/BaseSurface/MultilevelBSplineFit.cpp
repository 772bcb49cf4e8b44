#include "MultilevelBSplineFit.h"

#include "CubicBSpline.h"
#include "Error.h"
#include "LeastSquaresLevel.h"
#include "Parallel.h"
#include "SpanMoments.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace pointdetail
{

namespace
{

// delta (3 coordinates) and omega per control point; plain sums, so threads and processes
// accumulate their own and add them up.
struct Accumulator
{
  std::vector<Vector3> Delta;
  std::vector<double> Omega;

  explicit Accumulator(std::size_t size)
    : Delta(size, Vector3::Zero())
    , Omega(size, 0.0)
  {
  }
};

// The affine least-squares fit of the points, x ~ Mean + Slopes^T (u - MeanUV).
struct AffineFit
{
  Vector2 MeanUV = Vector2::Zero();
  Vector3 Mean = Vector3::Zero();
  Eigen::Matrix<double, 2, 3> Slopes = Eigen::Matrix<double, 2, 3>::Zero(); // rows: d/du, d/dv

  Vector3 operator()(const Vector2& uv) const
  {
    return this->Mean + this->Slopes.transpose() * (uv - this->MeanUV);
  }

  // as a lattice: control point (i,j) of a uniform cubic B-spline sits at parameter
  // (umin + (i - 1) hu, vmin + (j - 1) hv) for a linear function
  BSplineLattice Lattice(int spansU, int spansV, const std::array<double, 4>& bounds) const
  {
    BSplineLattice lattice(spansU, spansV, bounds);
    for (int j = 0; j < lattice.SizeV(); ++j)
      for (int i = 0; i < lattice.SizeU(); ++i)
        lattice(i, j) = (*this)(Vector2(
          bounds[0] + (i - 1) * lattice.SpanWidthU(), bounds[2] + (j - 1) * lattice.SpanWidthV()));
    return lattice;
  }
};

// Sums over the points in chunks fixed by their count (ParallelReduce): the same to the bit
// on any number of threads.
template <int Size, typename Term>
std::vector<double> PointSums(std::size_t n, Term term)
{
  using Sums = Eigen::Matrix<double, Size, 1>;
  const Sums total = ParallelReduce(
    std::size_t(0), n, Sums(Sums::Zero()),
    [&](std::size_t begin, std::size_t end) {
      Sums part = Sums::Zero();
      for (std::size_t c = begin; c < end; ++c)
        part += term(c);
      return part;
    },
    [](Sums& sum, const Sums& part) { sum += part; }, 65536, 16);
  return std::vector<double>(total.data(), total.data() + Size);
}

AffineFit FitAffine(const Points2& uv, const Points3& xyz, double n, const ProcessGroup& processes)
{
  AffineFit fit;
  std::vector<double> first = PointSums<5>(uv.size(), [&](std::size_t c) {
    return (Eigen::Matrix<double, 5, 1>() << uv[c], xyz[c]).finished();
  }); // sums of u, v, x, y, z
  processes.Sum(first);
  fit.MeanUV = Vector2(first[0], first[1]) / n;
  fit.Mean = Vector3(first[2], first[3], first[4]) / n;
  // the centred second moments (a second pass: as exact as the serial fit): gram (2 x 2),
  // moments (2 x 3), column-major
  std::vector<double> second = PointSums<10>(uv.size(), [&](std::size_t c) {
    const Vector2 du = uv[c] - fit.MeanUV;
    Eigen::Matrix<double, 10, 1> terms;
    Eigen::Map<Eigen::Matrix2d>(terms.data()) = du * du.transpose();
    Eigen::Map<Eigen::Matrix<double, 2, 3>>(terms.data() + 4) =
      du * (xyz[c] - fit.Mean).transpose();
    return terms;
  });
  processes.Sum(second);
  const Eigen::Matrix2d gram = Eigen::Map<const Eigen::Matrix2d>(second.data());
  const Eigen::Matrix<double, 2, 3> moments =
    Eigen::Map<const Eigen::Matrix<double, 2, 3>>(second.data() + 4);
  // a degenerate parameter spread gives the constant fit
  const double scale = gram.trace();
  if (scale > 0.0 && std::abs(gram.determinant()) > 1e-12 * scale * scale)
  {
    fit.Slopes = gram.ldlt().solve(moments);
  }
  return fit;
}

// An orthonormal frame of the affine lattice `affine`: its slope along u, the part of its slope
// along v across that, and their normal (the identity where the slopes do not span a plane).
Eigen::Matrix3d AffineFrame(const BSplineLattice& affine)
{
  const Vector3 du = affine(1, 0) - affine(0, 0), dv = affine(0, 1) - affine(0, 0);
  const Vector3 normal = du.cross(dv);
  if (!(normal.norm() > 1e-12 * du.norm() * dv.norm()) || du.norm() == 0.0)
  {
    return Eigen::Matrix3d::Identity();
  }
  Eigen::Matrix3d frame;
  frame.col(0) = du.normalized();
  frame.col(2) = normal.normalized();
  frame.col(1) = frame.col(2).cross(frame.col(0));
  return frame;
}

// Whether the levels are least-squares fits (see LevelFit::Automatic) of `total` points (over
// every process: each decides alike).
bool UsesLeastSquares(const MultilevelFitOptions& options, double total)
{
  if (options.Method != LevelFit::Automatic)
  {
    return options.Method == LevelFit::LeastSquares;
  }
  const double finest = static_cast<double>(options.InitialSpansU) *
    static_cast<double>(options.InitialSpansV) * std::pow(4.0, options.NumberOfLevels - 1);
  return finest <= 16384.0 && finest <= total;
}

// Every level the least-squares fit at its resolution of what is not affine (`residual`, in the
// affine start's `frame`: frame^T (x - affine)), started from the coarser levels' surface;
// added to `result.Lattice`, the affine start.
void FitLevelsByLeastSquares(const Points2& uv, const Points3& residual,
  const Eigen::Matrix3d& frame, double total, const MultilevelFitOptions& options,
  const ProgressFunction& progress, MultilevelFitResult& result)
{
  const ProcessGroup& processes = options.Processes ? *options.Processes : ProcessGroup::Single();
  const int finer = 1 << (options.NumberOfLevels - 1);
  // the points summed once over the finest spans, then carried up level by level
  std::vector<SpanMoments> moments;
  moments.emplace_back(uv, residual, options.InitialSpansU * finer, options.InitialSpansV * finer,
    options.Bounds, processes);
  while (static_cast<int>(moments.size()) < options.NumberOfLevels)
    moments.push_back(moments.back().Coarsened());
  std::reverse(moments.begin(), moments.end());
  BSplineLattice affine = result.Lattice;
  BSplineLattice levels(options.InitialSpansU, options.InitialSpansV, options.Bounds);
  for (int level = 0; level < options.NumberOfLevels; ++level)
  {
    if (level > 0)
    {
      affine = affine.Refined();
      levels = levels.Refined();
    }
    double squares = 0.0;
    levels = FitLevelLeastSquares(
      moments[static_cast<std::size_t>(level)], levels, squares, options.Smoothing);
    result.LevelResiduals.push_back(std::sqrt(squares / total));
    result.Lattice = affine;
    for (std::size_t k = 0; k < affine.Size(); ++k)
      result.Lattice.Points()[k] += frame * levels.Points()[k];
    if (options.KeepLevels)
    {
      for (auto& coarser : result.CumulativeLevels)
        coarser = coarser.Refined();
      result.CumulativeLevels.push_back(result.Lattice);
    }
    if (progress)
      progress(static_cast<double>(level + 1) / options.NumberOfLevels);
  }
}

} // namespace

BSplineLattice ApproximateLevel(const Points2& uv, const Points3& values, int spansU, int spansV,
  const std::array<double, 4>& bounds, const ProcessGroup& processes)
{
  BSplineLattice lattice(spansU, spansV, bounds);
  const std::size_t size = lattice.Size();
  const int nu = lattice.SizeU();
  auto accumulate = [&](std::size_t begin, std::size_t end) {
    Accumulator local(size);
    for (std::size_t c = begin; c < end; ++c)
    {
      const LatticeSpan span = lattice.Locate(uv[c].x(), uv[c].y());
      double bu[4], bv[4];
      CubicBSpline::Values(span.S, bu);
      CubicBSpline::Values(span.T, bv);
      double w[16];
      double sum2 = 0.0;
      for (int l = 0; l < 4; ++l)
      {
        for (int k = 0; k < 4; ++k)
        {
          w[k + 4 * l] = bu[k] * bv[l];
          sum2 += w[k + 4 * l] * w[k + 4 * l];
        }
      }
      // phi_c = w z / sum w^2 ; delta += w^2 phi_c ; omega += w^2
      const Vector3 scaled = values[c] / sum2;
      for (int l = 0; l < 4; ++l)
      {
        const int row = span.I + (span.J + l) * nu;
        for (int k = 0; k < 4; ++k)
        {
          const double wk = w[k + 4 * l];
          const double w2 = wk * wk;
          local.Delta[row + k] += (w2 * wk) * scaled;
          local.Omega[row + k] += w2;
        }
      }
    }
    return local;
  };
  auto add = [size](Accumulator& total, const Accumulator& part) {
    for (std::size_t i = 0; i < size; ++i)
    {
      total.Delta[i] += part.Delta[i];
      total.Omega[i] += part.Omega[i];
    }
  };
  // (an accumulator per chunk: a few chunks only, the finest lattices are large)
  Accumulator total = ParallelReduce(0, uv.size(), Accumulator(size), accumulate, add, 4096, 16);
  if (processes.Size() > 1)
  {
    std::vector<double> sums(4 * size);
    for (std::size_t i = 0; i < size; ++i)
    {
      std::copy(total.Delta[i].data(), total.Delta[i].data() + 3, sums.data() + 3 * i);
      sums[3 * size + i] = total.Omega[i];
    }
    processes.Sum(sums);
    for (std::size_t i = 0; i < size; ++i)
    {
      total.Delta[i] = Vector3(sums[3 * i], sums[3 * i + 1], sums[3 * i + 2]);
      total.Omega[i] = sums[3 * size + i];
    }
  }
  auto& phi = lattice.Points();
  for (std::size_t i = 0; i < size; ++i)
  {
    phi[i] = total.Omega[i] > 0.0 ? Vector3(total.Delta[i] / total.Omega[i]) : Vector3::Zero();
  }
  return lattice;
}

MultilevelFitResult FitMultilevelBSpline(const Points2& uvAll, const Points3& xyzAll,
  const IndexList& subset, const MultilevelFitOptions& options, const ProgressFunction& progress)
{
  if (uvAll.size() != xyzAll.size())
  {
    throw Error("the numbers of parameters and points differ");
  }
  if (options.NumberOfLevels < 1)
  {
    throw Error("the number of levels must be at least 1");
  }
  if (options.InitialSpansU < 1 || options.InitialSpansV < 1)
  {
    throw Error("the initial lattice needs at least one span along u and v");
  }
  if (!(options.Smoothing >= 0.0) || !std::isfinite(options.Smoothing))
  {
    // (checked whichever way the levels are fitted: MBA's levels ignore it)
    throw Error("the smoothing of the base surface must be a finite number >= 0");
  }
  if (options.NumberOfLevels > 16 ||
    (static_cast<double>(options.InitialSpansU) * std::pow(2.0, options.NumberOfLevels - 1)) *
        (static_cast<double>(options.InitialSpansV) * std::pow(2.0, options.NumberOfLevels - 1)) >
      6.4e7)
  {
    throw Error("the finest lattice would have more than 64 million spans: use fewer levels or "
                "a smaller initial lattice");
  }
  const auto& b = options.Bounds;
  if (!(b[1] > b[0]) || !(b[3] > b[2]) || !std::isfinite(b[0]) || !std::isfinite(b[1]) ||
    !std::isfinite(b[2]) || !std::isfinite(b[3]))
  {
    throw Error("the parameter bounds are empty or not finite");
  }

  // how many points there are to fit, over all processes
  const std::size_t n = subset.empty() ? uvAll.size() : subset.size();
  std::vector<double> count{ static_cast<double>(n) };
  const ProcessGroup& processes = options.Processes ? *options.Processes : ProcessGroup::Single();
  processes.Sum(count);
  const double total = count[0]; // over all processes
  if (total == 0.0)
  {
    throw Error("no points to fit");
  }
  for (Index source : subset)
  {
    if (source < 0 || static_cast<std::size_t>(source) >= uvAll.size())
    {
      throw Error("a fitting subset index is out of range");
    }
  }
  // (the points in an order of their geometry for the least-squares levels: a least-squares
  // level amplifies the rounding of its sums where few points hold a control point, and in this
  // order every sum, from the affine start's on, is the same whatever order the points came in)
  const bool leastSquares = UsesLeastSquares(options, total);
  std::vector<std::size_t> order;
  if (leastSquares)
  {
    const int finer = 1 << (options.NumberOfLevels - 1);
    order = SpanMoments::GeometricOrder(
      uvAll, xyzAll, subset, options.InitialSpansU * finer, options.InitialSpansV * finer, b);
  }
  // the points to fit, in that order, with parameters clamped into the domain (one copy: in fresh
  // pages a copy of a million points costs a tenth of the fit)
  Points2 uv(n);
  Points3 residual(n);
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c)
    {
      const std::size_t k = order.empty() ? c : order[c];
      const std::size_t source = subset.empty() ? k : static_cast<std::size_t>(subset[k]);
      uv[c] = Vector2(
        std::clamp(uvAll[source].x(), b[0], b[1]), std::clamp(uvAll[source].y(), b[2], b[3]));
      residual[c] = xyzAll[source];
    }
  });
  order = std::vector<std::size_t>();

  // Start from the least-squares affine map a + b u + c v, which a cubic B-spline reproduces
  // exactly: the levels then fit only what is not affine, a plane stays exactly a plane, and
  // coarse bases are not pulled towards the origin where the data is sparse.
  MultilevelFitResult result;
  const AffineFit affine = FitAffine(uv, residual, total, processes);
  result.Lattice = affine.Lattice(options.InitialSpansU, options.InitialSpansV, b);
  // What is not affine. The least-squares levels are solved in the affine start's frame (its two
  // slopes and their normal): a planar patch's residuals then have no normal coordinate at all,
  // which the solve of a level whose border control points few points reach would otherwise mix
  // in from the rounding of the other two (a plane stays a plane to 1e-12, not 1e-9).
  const Eigen::Matrix3d frame =
    leastSquares ? AffineFrame(result.Lattice) : Eigen::Matrix3d(Eigen::Matrix3d::Identity());
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c)
    {
      residual[c] = frame.transpose() * (residual[c] - affine(uv[c]));
    }
  });
  if (leastSquares)
  {
    FitLevelsByLeastSquares(uv, residual, frame, total, options, progress, result);
    return result;
  }
  int spansU = options.InitialSpansU;
  int spansV = options.InitialSpansV;
  for (int level = 0; level < options.NumberOfLevels; ++level)
  {
    BSplineLattice levelLattice = ApproximateLevel(uv, residual, spansU, spansV, b, processes);
    const double sum2 = ParallelReduce(
      std::size_t(0), n, 0.0,
      [&](std::size_t begin, std::size_t end) {
        double local = 0.0;
        for (std::size_t c = begin; c < end; ++c)
        {
          residual[c] -= levelLattice.Evaluate(uv[c].x(), uv[c].y());
          local += residual[c].squaredNorm();
        }
        return local;
      },
      [](double& total, double part) { total += part; });
    std::vector<double> squares{ sum2 };
    processes.Sum(squares);
    result.LevelResiduals.push_back(std::sqrt(squares[0] / total));

    if (level > 0)
    {
      result.Lattice = result.Lattice.Refined();
    }
    result.Lattice += levelLattice;
    if (options.KeepLevels)
    {
      for (auto& coarser : result.CumulativeLevels)
      {
        coarser = coarser.Refined();
      }
      result.CumulativeLevels.push_back(result.Lattice);
    }
    spansU *= 2;
    spansV *= 2;
    if (progress)
    {
      progress(static_cast<double>(level + 1) / options.NumberOfLevels);
    }
  }
  return result;
}

} // namespace pointdetail
