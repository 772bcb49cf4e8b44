#include "LeastSquaresLevel.h"

#include "Error.h"
#include "Parallel.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>

namespace pointdetail
{

namespace
{
constexpr int Band = 7; // a control point couples with those up to 3 away along u and v
constexpr int Slots = Band * Band;
constexpr int D = SpanMoments::Degree + 1;
constexpr int DV = SpanMoments::ValueDegree + 1;

// The cubic B-spline basis on a span as polynomials in its local coordinate: B_i(s) =
// sum_p Single[i][p] s^p, and B_i(s) B_k(s) = sum_p Product[i][k][p] s^p.
struct BasisPolynomials
{
  double Single[4][DV];
  double Product[4][4][D];

  BasisPolynomials()
    : Single{ { 1.0 / 6, -3.0 / 6, 3.0 / 6, -1.0 / 6 }, { 4.0 / 6, 0.0, -6.0 / 6, 3.0 / 6 },
      { 1.0 / 6, 3.0 / 6, 3.0 / 6, -3.0 / 6 }, { 0.0, 0.0, 0.0, 1.0 / 6 } }
    , Product{}
  {
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 4; ++k)
        for (int p = 0; p < DV; ++p)
          for (int q = 0; q < DV; ++q)
            this->Product[i][k][p + q] += this->Single[i][p] * this->Single[k][q];
  }
};

// The normal equations of a level, A G = B: row r's coupling with the control point (di, dj)
// away at slot (di + 3) + Band (dj + 3).
struct NormalEquations
{
  int SizeU = 0, SizeV = 0;
  std::vector<double> A;
  std::vector<Vector3> B;

  NormalEquations(int sizeU, int sizeV)
    : SizeU(sizeU)
    , SizeV(sizeV)
    , A(static_cast<std::size_t>(sizeU) * sizeV * Slots, 0.0)
    , B(static_cast<std::size_t>(sizeU) * sizeV, Vector3::Zero())
  {
  }

  void Add(const NormalEquations& other)
  {
    for (std::size_t k = 0; k < this->A.size(); ++k)
      this->A[k] += other.A[k];
    for (std::size_t k = 0; k < this->B.size(); ++k)
      this->B[k] += other.B[k];
  }

  double Diagonal(std::size_t row) const { return this->A[row * Slots + 3 + Band * 3]; }

  // y = A x
  void Multiply(const std::vector<Vector3>& x, std::vector<Vector3>& y) const
  {
    ParallelFor(0, static_cast<std::size_t>(this->SizeV), [&](std::size_t begin, std::size_t end) {
      for (int j = static_cast<int>(begin); j < static_cast<int>(end); ++j)
        for (int i = 0; i < this->SizeU; ++i)
        {
          const std::size_t row = static_cast<std::size_t>(i + j * this->SizeU);
          const double* a = this->A.data() + row * Slots;
          Vector3 sum = Vector3::Zero();
          for (int dj = -3; dj <= 3; ++dj)
          {
            if (j + dj < 0 || j + dj >= this->SizeV)
              continue;
            for (int di = -3; di <= 3; ++di)
            {
              const double value = a[(di + 3) + Band * (dj + 3)];
              if (value != 0.0)
                sum += value * x[row + di + static_cast<std::ptrdiff_t>(dj) * this->SizeU];
            }
          }
          y[row] = sum;
        }
    });
  }
};

// The span (i, j)'s share of the normal equations: its control points are (i + k, j + l).
void AddSpan(const SpanMoments& moments, const BasisPolynomials& basis, int i, int j,
  NormalEquations& equations)
{
  const double* m = moments.PowerSums(i, j);
  const Vector3* x = moments.ValueSums(i, j);
  // along t first: r[l][n][p] = sum_q m[p + D q] Product[l][n][q]
  double r[4][4][D];
  for (int l = 0; l < 4; ++l)
    for (int n = l; n < 4; ++n)
      for (int p = 0; p < D; ++p)
      {
        double sum = 0.0;
        for (int q = 0; q < D; ++q)
          sum += m[p + D * q] * basis.Product[l][n][q];
        r[l][n][p] = r[n][l][p] = sum;
      }
  const int sizeU = equations.SizeU;
  for (int l = 0; l < 4; ++l)
    for (int k = 0; k < 4; ++k)
    {
      const std::size_t row = static_cast<std::size_t>((i + k) + (j + l) * sizeU);
      double* a = equations.A.data() + row * Slots;
      for (int n = 0; n < 4; ++n)
        for (int o = 0; o < 4; ++o)
        {
          double sum = 0.0;
          for (int p = 0; p < D; ++p)
            sum += basis.Product[k][o][p] * r[l][n][p];
          a[(o - k + 3) + Band * (n - l + 3)] += sum;
        }
    }
  // the right-hand side: sum_c B_k(s) B_l(t) x_c
  Vector3 y[4][DV];
  for (int l = 0; l < 4; ++l)
    for (int p = 0; p < DV; ++p)
    {
      Vector3 sum = Vector3::Zero();
      for (int q = 0; q < DV; ++q)
        sum += basis.Single[l][q] * x[p + DV * q];
      y[l][p] = sum;
    }
  for (int l = 0; l < 4; ++l)
    for (int k = 0; k < 4; ++k)
    {
      Vector3 sum = Vector3::Zero();
      for (int p = 0; p < DV; ++p)
        sum += basis.Single[k][p] * y[l][p];
      equations.B[static_cast<std::size_t>((i + k) + (j + l) * sizeU)] += sum;
    }
}

NormalEquations Assemble(const SpanMoments& moments, int sizeU, int sizeV)
{
  const BasisPolynomials basis;
  // (a copy of the equations per chunk: a few chunks, fixed by the range, summed in order)
  return ParallelReduce(
    std::size_t(0), static_cast<std::size_t>(moments.SpansV()), NormalEquations(sizeU, sizeV),
    [&](std::size_t begin, std::size_t end) {
      NormalEquations part(sizeU, sizeV);
      for (int j = static_cast<int>(begin); j < static_cast<int>(end); ++j)
        for (int i = 0; i < moments.SpansU(); ++i)
          if (moments.Holds(i, j))
            AddSpan(moments, basis, i, j, part);
      return part;
    },
    [](NormalEquations& total, const NormalEquations& part) { total.Add(part); }, 8, 4);
}

// The third-derivative energy of the lattice's surface, E = sum over spans of
//   int int rho^3 f_sss^2 + 3 rho f_sst^2 + 3 / rho f_stt^2 + 1 / rho^3 f_ttt^2 ds dt
// (rho the span's height over its width: the energy in the parameters' own lengths, scaled to
// the span), as the band of its matrix: E = G^T K G. Polynomials up to degree 2 cost nothing.
std::vector<double> ThirdDerivativeEnergy(int spansU, int spansV, double rho)
{
  const BasisPolynomials basis;
  // gram[a][i][k] = int_0^1 B_i^(a)(s) B_k^(a)(s) ds
  double gram[4][4][4] = {};
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 4; ++k)
        for (int p = a; p < DV; ++p)
          for (int q = a; q < DV; ++q)
          {
            double fp = 1.0, fq = 1.0; // d^a/ds^a s^p = p!/(p-a)! s^(p-a)
            for (int r = 0; r < a; ++r)
            {
              fp *= p - r;
              fq *= q - r;
            }
            gram[a][i][k] +=
              basis.Single[i][p] * basis.Single[k][q] * fp * fq / (p + q - 2 * a + 1);
          }
  const double weights[4] = { rho * rho * rho, 3.0 * rho, 3.0 / rho, 1.0 / (rho * rho * rho) };
  double block[4][4][4][4] = {}; // [k][l][o][n]: control point (k, l) with (o, n)
  for (int term = 0; term < 4; ++term)
    for (int k = 0; k < 4; ++k)
      for (int l = 0; l < 4; ++l)
        for (int o = 0; o < 4; ++o)
          for (int n = 0; n < 4; ++n)
            block[k][l][o][n] += weights[term] * gram[3 - term][k][o] * gram[term][l][n];
  const int sizeU = spansU + 3;
  std::vector<double> band(static_cast<std::size_t>(sizeU) * (spansV + 3) * Slots, 0.0);
  for (int j = 0; j < spansV; ++j)
    for (int i = 0; i < spansU; ++i)
      for (int l = 0; l < 4; ++l)
        for (int k = 0; k < 4; ++k)
        {
          double* a = band.data() + static_cast<std::size_t>((i + k) + (j + l) * sizeU) * Slots;
          for (int n = 0; n < 4; ++n)
            for (int o = 0; o < 4; ++o)
              a[(o - k + 3) + Band * (n - l + 3)] += block[k][l][o][n];
        }
  return band;
}

// (A + weight K + ridge) G = B + ridge G0, K the third-derivative energy (ThirdDerivativeEnergy),
// ridge = relative diag(A) + floor I, solved directly (a sparse
// LDL^T: the matrix couples control points up to 3 apart, and a control point that few points
// reach makes it too ill-conditioned for conjugate gradients to settle in a few steps)
void Solve(const NormalEquations& equations, const std::vector<double>& energy, double weight,
  double relative, double floor, std::vector<Vector3>& g)
{
  const Eigen::Index size = static_cast<Eigen::Index>(g.size());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(g.size() * Slots / 2);
  Eigen::MatrixX3d right(size, 3);
  for (int j = 0; j < equations.SizeV; ++j)
    for (int i = 0; i < equations.SizeU; ++i)
    {
      const std::size_t row = static_cast<std::size_t>(i + j * equations.SizeU);
      const double* a = equations.A.data() + row * Slots;
      const double ridge = relative * equations.Diagonal(row) + floor;
      for (int dj = 0; dj <= 3; ++dj) // (the lower triangle: columns after the row)
        for (int di = -3; di <= 3; ++di)
        {
          if ((dj == 0 && di < 0) || i + di < 0 || i + di >= equations.SizeU ||
            j + dj >= equations.SizeV)
            continue;
          const int slot = (di + 3) + Band * (dj + 3);
          const double value = a[slot] +
            (weight > 0.0 ? weight * energy[row * Slots + slot] : 0.0) +
            (di == 0 && dj == 0 ? ridge : 0.0);
          if (value != 0.0)
            entries.emplace_back(static_cast<Eigen::Index>(row + di + dj * equations.SizeU),
              static_cast<Eigen::Index>(row), value);
        }
      right.row(static_cast<Eigen::Index>(row)) = (equations.B[row] + ridge * g[row]).transpose();
    }
  Eigen::SparseMatrix<double> matrix(size, size);
  matrix.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> factor(matrix);
  if (factor.info() != Eigen::Success)
  {
    throw Error("the least-squares level's normal equations could not be factored");
  }
  const Eigen::MatrixX3d solution = factor.solve(right);
  for (Eigen::Index k = 0; k < size; ++k)
    g[static_cast<std::size_t>(k)] = solution.row(k).transpose();
}
} // namespace

BSplineLattice FitLevelLeastSquares(const SpanMoments& moments, const BSplineLattice& prior,
  double& residualSquares, double smoothing)
{
  if (prior.SpansU() != moments.SpansU() || prior.SpansV() != moments.SpansV())
  {
    throw Error("the prior lattice and the span moments differ in their spans");
  }
  if (!(smoothing >= 0.0) || !std::isfinite(smoothing))
  {
    throw Error("the smoothing of a least-squares level must be a finite number >= 0");
  }
  NormalEquations equations = Assemble(moments, prior.SizeU(), prior.SizeV());
  double largest = 0.0;
  for (std::size_t k = 0; k < prior.Size(); ++k)
    largest = std::max(largest, equations.Diagonal(k));
  BSplineLattice level = prior;
  std::vector<Vector3>& g = level.Points();
  if (largest > 0.0)
  {
    // the energy's weight: `smoothing` times the points a span
    double points = 0.0;
    for (int j = 0; j < moments.SpansV(); ++j)
      for (int i = 0; i < moments.SpansU(); ++i)
        points += moments.PowerSums(i, j)[0];
    const double weight = smoothing * points / (moments.SpansU() * moments.SpansV());
    const std::vector<double> energy = weight > 0.0
      ? ThirdDerivativeEnergy(
          moments.SpansU(), moments.SpansV(), prior.SpanWidthV() / prior.SpanWidthU())
      : std::vector<double>();
    Solve(equations, energy, weight, RidgeOfDiagonal, RidgeOfLargest * largest, g);
  }
  // sum |f_G - x|^2 = sum |x|^2 - 2 G.B + G.A G
  std::vector<Vector3> product(g.size());
  equations.Multiply(g, product);
  double squares = moments.SquaredNormSum();
  for (std::size_t k = 0; k < g.size(); ++k)
    squares += g[k].dot(product[k]) - 2.0 * g[k].dot(equations.B[k]);
  residualSquares = std::max(squares, 0.0);
  return level;
}

} // namespace pointdetail
