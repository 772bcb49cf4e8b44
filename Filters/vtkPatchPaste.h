/**
 * @class   vtkPatchPaste
 * @brief   pastes a patch onto a host surface so that it moves with the host's base surface
 *
 * vtkPatchPaste is cut and paste (Xiao et al. 2007): the patch Y (any point set, placed where
 * it should land on the host) is expressed as local affine coordinates (u, v, r, s, t) over the
 * host's base surface, so that vtkGeometricDetailMapping carries it along with every edit of
 * that surface, its own detail kept.
 *
 * The region X_s of the host that Y covers is found by spatial subdivision: the host points
 * within SearchRadiusFactor times Y's radius of its centroid, then a k-d tree over Y's
 * projections onto the reference plane H of X_s (covariance analysis) for a coverage test: a
 * host point is covered when the projections of Y around it (within CoverageRadius times Y's
 * spacing) leave no angular gap wider than CoverageGap and its base surface normal lies within
 * CoverageAngle of H's (which leaves out a fold curling under Y, or the far side of a thin
 * part). Each point of Y takes the host's parameter at its projection onto H (from the nearest
 * projections of X_s, blended linearly over their triangulation), refined to its foot point on
 * the base surface.
 *
 * Input port 0: the patch Y; optional point normals, then carried through mapping.
 * Input port 1: the host X with its point array `UV` (from vtkMeshlessParameterization or
 * vtkGeometricDetailExtraction).
 * Input port 2: the host's base surface lattice (output 0 of vtkMultilevelBSplineSurface).
 *
 * Output port 0: Y with point arrays `UV`, `Detail`, `DetailNormal` (with normals) ready for
 * vtkGeometricDetailMapping, and field data `ReferencePlane` (origin and normal of H),
 * `CoveredHostPoints` and `PatchSpacing`. Y's own arrays (a scan's Colors, Intensity, ...) ride
 * with its points; its `OriginalIds`, ids in the model it was cut from, become
 * `SourceOriginalIds`.
 * Output port 1: the host without the points Y covers (all arrays and field data kept), so that
 * the two outputs mapped onto one lattice make the pasted surface without overlap or gap.
 *
 * @sa vtkGeometricDetailMapping vtkGeometricDetailExtraction vtkGeometricDetailBlend
 */
#ifndef vtkPatchPaste_h
#define vtkPatchPaste_h

#include "PointDetailFiltersModule.h"

#include "vtkPointDetailAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkPatchPaste : public vtkPointDetailAlgorithm
{
public:
  static vtkPatchPaste* New();
  vtkTypeMacro(vtkPatchPaste, vtkPointDetailAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The host surface (input port 1) and its base surface lattice (input port 2).
   */
  void SetHostConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetHostData(vtkDataObject* host) { this->SetInputData(1, host); }
  void SetLatticeConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  void SetLatticeData(vtkDataObject* lattice) { this->SetInputData(2, lattice); }

  ///@{
  /**
   * Host points searched: within this multiple of the patch's radius of its centroid.
   * Default 1.5.
   */
  vtkSetClampMacro(SearchRadiusFactor, double, 1.0, 100.0);
  vtkGetMacro(SearchRadiusFactor, double);
  ///@}

  ///@{
  /**
   * The coverage test: patch projections within CoverageRadius patch spacings of a host point
   * (default 2.5) must leave no angular gap wider than CoverageGap degrees (default 135).
   */
  vtkSetClampMacro(CoverageRadius, double, 1.0, 100.0);
  vtkGetMacro(CoverageRadius, double);
  vtkSetClampMacro(CoverageGap, double, 10.0, 359.0);
  vtkGetMacro(CoverageGap, double);
  ///@}

  ///@{
  /**
   * A covered host point's base surface normal lies within this angle (degrees) of the
   * reference plane's. Default 60.
   */
  vtkSetClampMacro(CoverageAngle, double, 1.0, 180.0);
  vtkGetMacro(CoverageAngle, double);
  ///@}

  ///@{
  /**
   * How far, in spans, a patch point's foot point may leave the host's parameter domain.
   * Default 0.5.
   */
  vtkSetClampMacro(DomainMargin, double, 0.0, 10.0);
  vtkGetMacro(DomainMargin, double);
  ///@}

protected:
  vtkPatchPaste();
  ~vtkPatchPaste() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SearchRadiusFactor = 1.5;
  double CoverageRadius = 2.5;
  double CoverageGap = 135.0;
  double CoverageAngle = 60.0;
  double DomainMargin = 0.5;

private:
  vtkPatchPaste(const vtkPatchPaste&) = delete;
  void operator=(const vtkPatchPaste&) = delete;
};

#endif
