/**
 * @class   vtkGeometricDetailBlend
 * @brief   blends a mapped detail into a target's own detail across a C1 transition belt
 *
 * vtkGeometricDetailBlend rebuilds the target patch N as
 *
 *     N' = N~ + (1 - F) D_N + F D_M,
 *
 * where N~ is the target's base surface (input 2), D_N the target's own detail (input 0's
 * `Detail`), D_M a detail mapped onto the target (input 1's `Detail` times SourceDetailScale,
 * read at each target
 * point's (u,v) by linear interpolation over the Delaunay triangulation of input 1's
 * parameters) and F a C1 blending function over the parameter domain: 1 in the effective
 * region, 0 outside the filter region, 3x^2 - 2x^3 across the belt between them. Inside the
 * effective region the result carries D_M, outside the filter region it is the target
 * unchanged, and the belt joins them without a seam.
 *
 * Regions: see vtkDetailBeltAlgorithm (rectangles or disks).
 *
 * Input port 0: the target points with `UV` and `Detail` (and `DetailNormal` to carry normals).
 * Input port 1: the detail to blend in, points with `UV` and `Detail` over the same domain.
 * Input port 2: the target's base surface lattice.
 * Output: input 0 with blended points, `Detail` the blended detail, `TargetDetail` the input
 * detail, `BlendWeight` F, and `Normals`.
 *
 * Split over processes (vtkPointDetailAlgorithm): input 1, read by interpolation anywhere in the
 * domain, is gathered whole on every process; the lattice is shared; each process blends its
 * own target points.
 *
 * @sa vtkGeometricDetailExtraction vtkGeometricDetailMapping
 */
#ifndef vtkGeometricDetailBlend_h
#define vtkGeometricDetailBlend_h

#include "PointDetailFiltersModule.h"

#include "vtkDetailBeltAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkGeometricDetailBlend : public vtkDetailBeltAlgorithm
{
public:
  static vtkGeometricDetailBlend* New();
  vtkTypeMacro(vtkGeometricDetailBlend, vtkDetailBeltAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The detail to blend in (input port 1) and the target's lattice (input port 2).
   */
  void SetSourceDetailConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }
  void SetSourceDetailData(vtkDataObject* data) { this->SetInputData(1, data); }
  void SetLatticeConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  void SetLatticeData(vtkDataObject* lattice) { this->SetInputData(2, lattice); }

  ///@{
  /**
   * Scale of the blended-in detail D_M, for a source whose base surface is larger or smaller
   * than the target's (for example the ratio of the patches' sizes). Default 1.
   */
  vtkSetMacro(SourceDetailScale, double);
  vtkGetMacro(SourceDetailScale, double);
  ///@}

protected:
  vtkGeometricDetailBlend();
  ~vtkGeometricDetailBlend() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SourceDetailScale = 1.0;

private:
  vtkGeometricDetailBlend(const vtkGeometricDetailBlend&) = delete;
  void operator=(const vtkGeometricDetailBlend&) = delete;
};

#endif
