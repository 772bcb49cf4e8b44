#include "DetailExtraction.h"

#include "Error.h"
#include "Parallel.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

namespace pointdetail
{

Vector2 ProjectOntoSurface(const BSplineLattice& lattice, const Vector3& p, const Vector2& start,
  double margin, int maximumIterations, SurfaceSample* result)
{
  // Newton's method on |f(u,v) - p|^2, with the curvature terms: Gauss-Newton alone converges
  // only linearly for points off the surface, which detail points are by definition. A step
  // that reduces neither the distance nor (near the minimum) the gradient is halved; the
  // iteration stops when the offset is normal to the surface to 1e-15 of its length, or when
  // no step helps.
  const auto& b = lattice.Bounds();
  const double mu = margin * lattice.SpanWidthU();
  const double mv = margin * lattice.SpanWidthV();
  auto clampToDomain = [&](const Vector2& x) {
    return Vector2(
      std::clamp(x.x(), b[0] - mu, b[1] + mu), std::clamp(x.y(), b[2] - mv, b[3] + mv));
  };
  Vector2 x = clampToDomain(start);
  SurfaceSample2 sample = lattice.SampleWithCurvature(x.x(), x.y());
  double error = (p - sample.Position).squaredNorm();
  for (int iteration = 0; iteration < maximumIterations && error > 0.0; ++iteration)
  {
    const Vector3 d = p - sample.Position;
    const Vector2 gradient(sample.Du.dot(d), sample.Dv.dot(d));
    const double du2 = sample.Du.squaredNorm();
    const double dv2 = sample.Dv.squaredNorm();
    if (gradient.squaredNorm() <= 1e-30 * error * (du2 + dv2))
    {
      break; // d is normal to the surface
    }
    Eigen::Matrix2d hessian;
    hessian << du2 - d.dot(sample.Duu), sample.Du.dot(sample.Dv) - d.dot(sample.Duv),
      sample.Du.dot(sample.Dv) - d.dot(sample.Duv), dv2 - d.dot(sample.Dvv);
    Vector2 step;
    if (hessian.determinant() > 1e-12 * (du2 + dv2) * (du2 + dv2) && hessian(0, 0) > 0)
    {
      step = hessian.inverse() * gradient;
    }
    else
    {
      // a saddle of the distance (the point lies beyond a centre of curvature, common for far
      // detail points over a curved coarse base) or parallel tangents: Newton's step with the
      // curvatures' absolute values goes down along the negative curvature as well, where
      // Gauss-Newton's step zigzags across it for dozens of halved steps
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen;
      eigen.computeDirect(hessian);
      const double floor = 1e-6 * (du2 + dv2) + 1e-300;
      const Eigen::Vector2d magnitude = eigen.eigenvalues().cwiseAbs().cwiseMax(floor);
      step = eigen.eigenvectors() *
        (eigen.eigenvectors().transpose() * gradient).cwiseQuotient(magnitude);
    }
    // a step from x, halved until it reduces the distance (or, at the minimum, the gradient)
    auto descend = [&](Vector2 trialStep, int halvings) {
      for (int halving = 0; halving < halvings && trialStep.allFinite();
           ++halving, trialStep *= 0.5)
      {
        const Vector2 candidate = clampToDomain(x + trialStep);
        const SurfaceSample2 trial = lattice.SampleWithCurvature(candidate.x(), candidate.y());
        const double trialError = (p - trial.Position).squaredNorm();
        // at the minimum the distance is flat to rounding, and a step judged by it alone stops
        // some 1e-9 of the parameter short, where a lattice different in its last bits (summed
        // in another order over other processes) stops elsewhere: there the step must shrink
        // the gradient instead, and Newton's method goes on to the last bit
        const Vector3 td = p - trial.Position;
        const double noise = 1e-13 * std::sqrt(error) * p.norm(); // the rounding of |p - f|^2
        const bool flatter = trialError <= error + noise &&
          Vector2(trial.Du.dot(td), trial.Dv.dot(td)).squaredNorm() <
            0.25 * gradient.squaredNorm(); // (Newton's, not noise)
        if (trialError <= error || flatter)
        {
          const bool moved = candidate != x;
          x = candidate;
          sample = trial;
          error = trialError;
          return moved; // not moved: held at the domain's edge
        }
      }
      return false;
    };
    // within 1e-12 of the normal a step that helps neither is rounding: halving it is not worth
    // ten more samples
    const bool nearlyNormal = gradient.squaredNorm() <= 1e-24 * error * (du2 + dv2);
    bool improved = descend(step, nearlyNormal ? 1 : 10);
    if (!improved && gradient.squaredNorm() > 1e-16 * error * (du2 + dv2))
    {
      // Newton's step can be far too long where a curvature nearly vanishes; Gauss-Newton's is
      // always downhill, and halved far enough it helps unless x is the minimum (within 1e-8 of
      // the normal a failed step is rounding, as above, and forty samples would double the
      // extraction's time)
      Eigen::Matrix2d normal;
      normal << du2, sample.Du.dot(sample.Dv), sample.Du.dot(sample.Dv), dv2;
      normal.diagonal().array() += 1e-6 * (du2 + dv2) + 1e-300;
      improved = descend(normal.ldlt().solve(gradient), 40);
    }
    if (!improved)
    {
      break;
    }
  }
  if (result)
  {
    *result = sample;
  }
  return x;
}

Vector2 NearestParameter(const BSplineLattice& lattice, const Vector3& p)
{
  const auto& b = lattice.Bounds();
  const int n = 48;
  Vector2 best(b[0], b[2]);
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const Vector2 uv(b[0] + (b[1] - b[0]) * i / n, b[2] + (b[3] - b[2]) * j / n);
      const double d = (lattice.Evaluate(uv.x(), uv.y()) - p).squaredNorm();
      if (d < bestDistance)
      {
        bestDistance = d;
        best = uv;
      }
    }
  }
  return ProjectOntoSurface(lattice, p, best, 0.0, 20);
}

namespace
{
// the diagonal of the control points' bounding box
double ControlPointExtent(const BSplineLattice& lattice)
{
  Eigen::AlignedBox3d box;
  for (const auto& c : lattice.Points())
  {
    box.extend(c);
  }
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}
} // namespace

DetailExtractionResult ExtractDetail(const BSplineLattice& lattice, const Points2& uv,
  const Points3& xyz, const Points3& normals, const DetailExtractionOptions& options,
  const ProgressFunction& progress)
{
  const std::size_t n = xyz.size();
  if (uv.size() != n)
  {
    throw Error("the numbers of parameters and points differ");
  }
  if (!normals.empty() && normals.size() != n)
  {
    throw Error("the numbers of normals and points differ");
  }
  if (!lattice.IsValid())
  {
    throw Error("the base surface lattice is invalid (empty domain or non-finite control points)");
  }
  DetailExtractionResult result;
  result.UV.resize(n);
  result.Detail.resize(n);
  if (!normals.empty())
  {
    result.NormalCoefficients.resize(n);
  }
  std::atomic<std::size_t> degenerate{ 0 };
  std::atomic<std::size_t> tangentialPoints{ 0 };
  const double tangentialTolerance = 1e-9 * ControlPointExtent(lattice);
  double maximumTangential = 0.0;
  std::mutex maximumMutex;
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    double localTangential = 0.0;
    std::size_t localDegenerate = 0, localTangentialPoints = 0;
    for (std::size_t i = begin; i < end; ++i)
    {
      Vector2 x = uv[i];
      SurfaceSample sample;
      if (options.ProjectToBaseSurface)
      {
        x = ProjectOntoSurface(
          lattice, xyz[i], x, options.DomainMargin, options.MaximumIterations, &sample);
      }
      else
      {
        sample = lattice.Sample(x.x(), x.y());
      }
      const Vector3 d = xyz[i] - sample.Position;
      Vector3 detail = Vector3::Zero();
      // n is normal to f_u and f_v: t = d.n, and (r, s) solve the 2 x 2 Gram system
      const Vector3 n = sample.Normal();
      const double a = sample.Du.squaredNorm();
      const double b = sample.Du.dot(sample.Dv);
      const double c = sample.Dv.squaredNorm();
      const double determinant = a * c - b * b;
      if (n.squaredNorm() > 0.0 && determinant > 1e-24 * (a + c) * (a + c))
      {
        const double gu = sample.Du.dot(d);
        const double gv = sample.Dv.dot(d);
        detail =
          Vector3((c * gu - b * gv) / determinant, (a * gv - b * gu) / determinant, d.dot(n));
      }
      else
      {
        // parallel tangents: no affine frame; keep the whole offset as r along f_u if it exists
        ++localDegenerate;
        if (a > 0.0)
        {
          detail.x() = d.dot(sample.Du) / a;
        }
      }
      result.UV[i] = x;
      result.Detail[i] = detail;
      if (!normals.empty())
      {
        const Vector3& m = normals[i];
        result.NormalCoefficients[i] = Vector3(sample.Du.dot(m), sample.Dv.dot(m), n.dot(m));
      }
      const double tangential = (detail.x() * sample.Du + detail.y() * sample.Dv).norm();
      localTangential = std::max(localTangential, tangential);
      localTangentialPoints += tangential > tangentialTolerance ? 1 : 0;
    }
    degenerate += localDegenerate;
    tangentialPoints += localTangentialPoints;
    {
      std::lock_guard<std::mutex> lock(maximumMutex);
      maximumTangential = std::max(maximumTangential, localTangential);
    }
  });
  if (progress)
  {
    progress(1.0);
  }
  result.DegenerateFrames = degenerate;
  result.MaximumTangentialOffset = maximumTangential;
  result.TangentialPoints = options.ProjectToBaseSurface ? tangentialPoints.load() : 0;
  return result;
}

Vector3 ReconstructPoint(
  const BSplineLattice& lattice, const Vector2& uv, const Vector3& detail, double scale)
{
  const SurfaceSample sample = lattice.Sample(uv.x(), uv.y());
  return sample.Position +
    scale * (detail.x() * sample.Du + detail.y() * sample.Dv + detail.z() * sample.Normal());
}

} // namespace pointdetail
