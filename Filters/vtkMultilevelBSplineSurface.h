/**
 * @class   vtkMultilevelBSplineSurface
 * @brief   fits a multilevel B-spline base surface to parameterized points
 *
 * vtkMultilevelBSplineSurface approximates the points of its input as a bicubic B-spline
 * surface f(u,v) over their parameters (Lee, Wolberg & Shin, "Scattered data interpolation
 * with multilevel B-splines", 1997). The coarsest lattice has InitialLatticeSize spans along
 * u and v; each of the NumberOfLevels levels doubles the spans and fits what the coarser levels
 * left. All levels are combined by B-spline refinement into one lattice, so the base surface a
 * user edits is a single control net. Fewer levels give a smoother base surface (the detail
 * then carries more of the shape); more levels follow the points more closely.
 *
 * The fit starts from the least-squares affine map of (u,v) to the points, which a cubic
 * B-spline reproduces exactly: a planar patch gives a planar base surface. FitMethod says how
 * each level is fitted: by default (Automatic) as the least-squares fit at its resolution, the
 * best its lattice can represent, so that a coarse level stands on the surface and the levels'
 * frequency bands separate (MBA's local averages make a coarse level a smoothed copy of the data
 * that sinks into its curvature: 0.008 off a unit sphere's cap at 3 levels, p99); beyond a finest
 * lattice of 16,384 spans (128 x 128), or of more spans than points, where the solve of the finest
 * level's normal equations costs more than the paper's approximation of every level, by that
 * approximation (Approximation, also to be chosen).
 *
 * Input: a vtkPolyData (points, with or without cells) with a 2-component point array `UV` (from
 * vtkMeshlessParameterization). With FitOnSimplifiedSubset, only the points whose `Simplified`
 * array is non-zero are fitted (the paper's acceleration); the output surface is still evaluated at
 * every point.
 *
 * Output port 0: the lattice, a vtkPolyData whose points are the (nu x nv) control points,
 * control point (i,j) (i along u) being point i + j * nu, with the control net as quads and
 * field data `LatticeDimensions` = (nu, nv), `ParameterBounds` = (umin, umax, vmin, vmax) and
 * `LevelResiduals` (root-mean-square distance of the fitted points after each level); point
 * data `LatticeIndex` = (i, j).
 *
 * Output port 1: the input with every point moved onto the base surface at its (u,v), with
 * the base surface's unit `Normals`; all input arrays are passed.
 *
 * Split over processes (vtkPointDetailAlgorithm): the fit is made of sums over the points (the
 * affine start's moments, each level's span moments or delta and omega per control point, the
 * residuals), which are added across processes: every process outputs the serial lattice, and
 * output 1 for its own points.
 *
 * @sa vtkMeshlessParameterization vtkGeometricDetailExtraction vtkGeometricDetailMapping
 */
#ifndef vtkMultilevelBSplineSurface_h
#define vtkMultilevelBSplineSurface_h

#include "PointDetailFiltersModule.h"

#include "vtkPointDetailAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkMultilevelBSplineSurface : public vtkPointDetailAlgorithm
{
public:
  static vtkMultilevelBSplineSurface* New();
  vtkTypeMacro(vtkMultilevelBSplineSurface, vtkPointDetailAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of levels of the hierarchy (the frequency band of the base surface), at least 1.
   * Default 5.
   */
  vtkSetClampMacro(NumberOfLevels, int, 1, 16);
  vtkGetMacro(NumberOfLevels, int);
  ///@}

  ///@{
  /**
   * How each level is fitted (pointdetail::LevelFit): Automatic (0, the default),
   * LeastSquares (1) or Approximation (2, the paper's MBA).
   */
  enum FitMethods
  {
    AUTOMATIC = 0,
    LEAST_SQUARES = 1,
    APPROXIMATION = 2
  };
  vtkSetClampMacro(FitMethod, int, AUTOMATIC, APPROXIMATION);
  vtkGetMacro(FitMethod, int);
  void SetFitMethodToLeastSquares() { this->SetFitMethod(LEAST_SQUARES); }
  void SetFitMethodToApproximation() { this->SetFitMethod(APPROXIMATION); }
  ///@}

  ///@{
  /**
   * Smoothing of least-squares levels, >= 0: the weight of the surface's third-derivative
   * energy against the points, in units of the level's spans and its points a span
   * (pointdetail::FitLevelLeastSquares). A wave of L spans is damped about by
   * 1 / (1 + Smoothing (2 pi / L)^6), a quadratic not at all. Default 0: each level is the best
   * approximation at its resolution. A few hundredths (0.02, the transfer's default) make each
   * level a low-pass of the points: a feature narrower than a span then stays in the detail whole
   * instead of leaving its local mean in the base. The MBA levels (FitMethod Approximation, or
   * Automatic beyond its least-squares range) ignore it.
   */
  vtkSetClampMacro(Smoothing, double, 0.0, 1e6);
  vtkGetMacro(Smoothing, double);
  ///@}

  ///@{
  /**
   * Number of spans of the coarsest lattice along u and v, at least 1 each; every further level
   * doubles them. Default (2, 2).
   */
  vtkSetVector2Macro(InitialLatticeSize, int);
  vtkGetVector2Macro(InitialLatticeSize, int);
  void SetInitialLatticeSize(int spans) { this->SetInitialLatticeSize(spans, spans); }
  ///@}

  ///@{
  /**
   * Fit only the points whose `Simplified` array is non-zero. Default off. When the input has
   * no `Simplified` array, all points are fitted.
   */
  vtkSetMacro(FitOnSimplifiedSubset, bool);
  vtkGetMacro(FitOnSimplifiedSubset, bool);
  vtkBooleanMacro(FitOnSimplifiedSubset, bool);
  ///@}

  ///@{
  /**
   * Parameter domain (umin, umax, vmin, vmax) of the lattice. By default (AutomaticBounds on)
   * it is the bounding rectangle of the input's `UV`.
   */
  vtkSetVector4Macro(ParameterBounds, double);
  vtkGetVector4Macro(ParameterBounds, double);
  vtkSetMacro(AutomaticBounds, bool);
  vtkGetMacro(AutomaticBounds, bool);
  vtkBooleanMacro(AutomaticBounds, bool);
  ///@}

  ///@{
  /**
   * Name of the parameter array. Default "UV".
   */
  vtkSetStringMacro(UVArrayName);
  vtkGetStringMacro(UVArrayName);
  ///@}

protected:
  vtkMultilevelBSplineSurface();
  ~vtkMultilevelBSplineSurface() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfLevels = 5;
  int FitMethod = AUTOMATIC;
  double Smoothing = 0.0;
  int InitialLatticeSize[2] = { 2, 2 };
  bool FitOnSimplifiedSubset = false;
  double ParameterBounds[4] = { 0.0, 1.0, 0.0, 1.0 };
  bool AutomaticBounds = true;
  char* UVArrayName = nullptr;

private:
  vtkMultilevelBSplineSurface(const vtkMultilevelBSplineSurface&) = delete;
  void operator=(const vtkMultilevelBSplineSurface&) = delete;
};

#endif
