/**
 * @class   vtkDetailBeltAlgorithm
 * @brief   base of the filters that blend one detail into another across a C1 belt
 *
 * The regions of the transition belt over the parameter domain: the blending function F is 1
 * in the effective region, 0 outside the filter region and 3x^2 - 2x^3 across the belt between
 * them. With RegionShape Rectangle, EffectiveRegion and FilterRegion are (umin, umax, vmin,
 * vmax) rectangles, F = F(u) F(v); with Disk, disks of EffectiveRadius and FilterRadius around
 * Center.
 *
 * @sa vtkGeometricDetailBlend vtkGeometricDetailTransfer
 */
#ifndef vtkDetailBeltAlgorithm_h
#define vtkDetailBeltAlgorithm_h

#include "PointDetailFiltersModule.h"

#include "vtkPointDetailAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkDetailBeltAlgorithm : public vtkPointDetailAlgorithm
{
public:
  vtkTypeMacro(vtkDetailBeltAlgorithm, vtkPointDetailAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum RegionShapes
  {
    Rectangle = 0,
    Disk = 1
  };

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

protected:
  vtkDetailBeltAlgorithm();
  ~vtkDetailBeltAlgorithm() override;

  int RegionShape = Rectangle;
  double EffectiveRegion[4] = { 0.3, 0.7, 0.3, 0.7 };
  double FilterRegion[4] = { 0.1, 0.9, 0.1, 0.9 };
  double Center[2] = { 0.5, 0.5 };
  double EffectiveRadius = 0.2;
  double FilterRadius = 0.4;

private:
  vtkDetailBeltAlgorithm(const vtkDetailBeltAlgorithm&) = delete;
  void operator=(const vtkDetailBeltAlgorithm&) = delete;
};

#endif
