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
 * Regions: with RegionShape Rectangle, EffectiveRegion and FilterRegion are (umin, umax, vmin,
 * vmax) rectangles, F = F(u) F(v); with Disk, disks of EffectiveRadius and FilterRadius around
 * Center.
 *
 * Input port 0: the target points with `UV` and `Detail` (and `DetailNormal` to carry normals).
 * Input port 1: the detail to blend in, points with `UV` and `Detail` over the same domain.
 * Input port 2: the target's base surface lattice.
 * Output: input 0 with blended points, `Detail` the blended detail, `TargetDetail` the input
 * detail, `BlendWeight` F, and `Normals`.
 *
 * @sa vtkGeometricDetailExtraction vtkGeometricDetailMapping
 */
#ifndef vtkGeometricDetailBlend_h
#define vtkGeometricDetailBlend_h

#include "PointDetailFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

class POINTDETAILFILTERS_EXPORT vtkGeometricDetailBlend : public vtkPolyDataAlgorithm
{
public:
  static vtkGeometricDetailBlend* New();
  vtkTypeMacro(vtkGeometricDetailBlend, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum RegionShapes
  {
    Rectangle = 0,
    Disk = 1
  };

  /**
   * The detail to blend in (input port 1) and the target's lattice (input port 2).
   */
  void SetSourceDetailConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSourceDetailData(vtkDataObject* data) { this->SetInputData(1, data); }
  void SetLatticeConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  void SetLatticeData(vtkDataObject* lattice) { this->SetInputData(2, lattice); }

  ///@{
  /**
   * Shape of the regions: Rectangle (default) or Disk.
   */
  vtkSetClampMacro(RegionShape, int, Rectangle, Disk);
  vtkGetMacro(RegionShape, int);
  void SetRegionShapeToRectangle() { this->SetRegionShape(Rectangle); }
  void SetRegionShapeToDisk() { this->SetRegionShape(Disk); }
  ///@}

  ///@{
  /**
   * Rectangles (umin, umax, vmin, vmax): F = 1 inside EffectiveRegion, 0 outside FilterRegion.
   * Defaults (0.3, 0.7, 0.3, 0.7) and (0.1, 0.9, 0.1, 0.9).
   */
  vtkSetVector4Macro(EffectiveRegion, double);
  vtkGetVector4Macro(EffectiveRegion, double);
  vtkSetVector4Macro(FilterRegion, double);
  vtkGetVector4Macro(FilterRegion, double);
  ///@}

  ///@{
  /**
   * Disks: centre (default (0.5, 0.5)) and radii (defaults 0.2 and 0.4).
   */
  vtkSetVector2Macro(Center, double);
  vtkGetVector2Macro(Center, double);
  vtkSetMacro(EffectiveRadius, double);
  vtkGetMacro(EffectiveRadius, double);
  vtkSetMacro(FilterRadius, double);
  vtkGetMacro(FilterRadius, double);
  ///@}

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

  int RegionShape = Rectangle;
  double EffectiveRegion[4] = { 0.3, 0.7, 0.3, 0.7 };
  double FilterRegion[4] = { 0.1, 0.9, 0.1, 0.9 };
  double Center[2] = { 0.5, 0.5 };
  double EffectiveRadius = 0.2;
  double FilterRadius = 0.4;
  double SourceDetailScale = 1.0;

private:
  vtkGeometricDetailBlend(const vtkGeometricDetailBlend&) = delete;
  void operator=(const vtkGeometricDetailBlend&) = delete;
};

#endif
