#include "DetailExtraction.h"

#include "Error.h"
#include "Parallel.h"

#include <Eigen/Dense>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

namespace pointdetail
{

namespace
{

Eigen::Matrix3d Frame(const SurfaceSample& sample)
{
  Eigen::Matrix3d frame;
  frame.col(0) = sample.Du;
  frame.col(1) = sample.Dv;
  frame.col(2) = sample.Normal();
  return frame;
}

} // namespace

Vector2 ProjectOntoSurface(const BSplineLattice& lattice, const Vector3& p, const Vector2& start,
  double margin, int maximumIterations)
{
  const auto& b = lattice.Bounds();
  const double mu = margin * lattice.SpanWidthU();
  const double mv = margin * lattice.SpanWidthV();
  auto clampToDomain = [&](const Vector2& x) {
    return Vector2(std::clamp(x.x(), b[0] - mu, b[1] + mu), std::clamp(x.y(), b[2] - mv, b[3] + mv));
  };
  Vector2 x = clampToDomain(start);
  SurfaceSample sample = lattice.Sample(x.x(), x.y());
  double error = (p - sample.Position).squaredNorm();
  double damping = 1e-6;
  const double tolerance = 1e-13 * std::max(lattice.SpanWidthU(), lattice.SpanWidthV());
  for (int iteration = 0; iteration < maximumIterations && error > 0.0; ++iteration)
  {
    const Vector3 d = p - sample.Position;
    Eigen::Matrix<double, 3, 2> jacobian;
    jacobian.col(0) = sample.Du;
    jacobian.col(1) = sample.Dv;
    Eigen::Matrix2d normal = jacobian.transpose() * jacobian;
    const Vector2 gradient = jacobian.transpose() * d;
    const double scale = std::max(normal.trace(), 1e-300);
    bool improved = false;
    for (int attempt = 0; attempt < 8 && !improved; ++attempt)
    {
      Eigen::Matrix2d damped = normal;
      damped.diagonal().array() += damping * scale;
      const Vector2 step = damped.ldlt().solve(gradient);
      if (!step.allFinite())
      {
        damping *= 100.0;
        continue;
      }
      const Vector2 candidate = clampToDomain(x + step);
      const SurfaceSample trial = lattice.Sample(candidate.x(), candidate.y());
      const double trialError = (p - trial.Position).squaredNorm();
      if (trialError <= error)
      {
        const double moved = (candidate - x).norm();
        x = candidate;
        sample = trial;
        error = trialError;
        damping = std::max(damping * 0.1, 1e-12);
        improved = true;
        if (moved < tolerance)
        {
          return x;
        }
      }
      else
      {
        damping *= 10.0;
      }
    }
    if (!improved)
    {
      break;
    }
  }
  return x;
}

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
  double maximumTangential = 0.0;
  std::mutex maximumMutex;
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    double localTangential = 0.0;
    std::size_t localDegenerate = 0;
    for (std::size_t i = begin; i < end; ++i)
    {
      Vector2 x = uv[i];
      if (options.ProjectToBaseSurface)
      {
        x = ProjectOntoSurface(lattice, xyz[i], x, options.DomainMargin, options.MaximumIterations);
      }
      const SurfaceSample sample = lattice.Sample(x.x(), x.y());
      const Eigen::Matrix3d frame = Frame(sample);
      const Vector3 d = xyz[i] - sample.Position;
      Eigen::FullPivLU<Eigen::Matrix3d> lu(frame);
      Vector3 detail;
      if (lu.rank() == 3)
      {
        detail = lu.solve(d);
      }
      else
      {
        // parallel tangents: no affine frame; keep the whole offset as r along f_u if it exists
        ++localDegenerate;
        detail = Vector3::Zero();
        const double du2 = sample.Du.squaredNorm();
        if (du2 > 0.0)
        {
          detail.x() = d.dot(sample.Du) / du2;
        }
      }
      result.UV[i] = x;
      result.Detail[i] = detail;
      if (!normals.empty())
      {
        result.NormalCoefficients[i] = frame.transpose() * normals[i];
      }
      localTangential = std::max(localTangential, (detail.x() * sample.Du + detail.y() * sample.Dv).norm());
    }
    degenerate += localDegenerate;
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
