/**
 * @class   vtkBaseSurfaceTwist
 * @brief   twists a base surface around a handle point
 *
 * vtkBaseSurfaceTwist rotates the base surface around an axis through a handle on it: by the
 * full Angle out to (1 - Falloff) Radius from the handle, then by an angle that falls to zero at
 * Radius with a C1 profile. The axis is the base surface's normal at the handle unless Axis is
 * set (non-zero). Map the detail onto the output with vtkGeometricDetailMapping: it turns with
 * the surface and keeps its height.
 *
 * Input: a base surface lattice. The handle is HandlePoint, projected onto the base surface
 * (the nearest surface point is the handle); it must lie on the patch.
 * Output: the twisted lattice (same shape), field data `HandleUV` and `EditLevel` (the level
 * used). Nothing beyond Radius plus two spans of that level moves.
 *
 * Split over processes (vtkPointDetailAlgorithm): the lattice and the other small inputs are
 * shared from the first process that has them, and every process computes the same lattice.
 *
 * @sa vtkBaseSurfaceSculpt vtkBaseSurfaceDirectFFD vtkGeometricDetailMapping
 */
#ifndef vtkBaseSurfaceTwist_h
#define vtkBaseSurfaceTwist_h

#include "PointDetailFiltersModule.h"

#include "vtkPointDetailAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkBaseSurfaceTwist : public vtkPointDetailAlgorithm
{
public:
  static vtkBaseSurfaceTwist* New();
  vtkTypeMacro(vtkBaseSurfaceTwist, vtkPointDetailAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The handle, in space; the nearest base surface point is used. Default (0, 0, 0).
   */
  vtkSetVector3Macro(HandlePoint, double);
  vtkGetVector3Macro(HandlePoint, double);
  ///@}

  ///@{
  /**
   * Angle in degrees, counter-clockwise about the axis. Default 0.
   */
  vtkSetMacro(Angle, double);
  vtkGetMacro(Angle, double);
  ///@}

  ///@{
  /**
   * Radius of the region that turns, in the surface's units (must be positive), and the
   * fraction of it over which the angle falls to zero (0 to 1]. Defaults 1 and 0.7.
   */
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  vtkSetMacro(Falloff, double);
  vtkGetMacro(Falloff, double);
  ///@}

  ///@{
  /**
   * Rotation axis; (0, 0, 0) (the default) uses the surface normal at the handle.
   */
  vtkSetVector3Macro(Axis, double);
  vtkGetVector3Macro(Axis, double);
  ///@}

  ///@{
  /**
   * Halvings of the base lattice the edit is made on (hierarchical editing, Forsey & Bartels):
   * a coarser level moves a wide region smoothly, level 0 the base lattice's own control
   * points. -1 (the default) chooses the level whose spacing matches the falloff band
   * (Falloff x Radius), as vtkBaseSurfaceSculpt does for a stroke's width.
   */
  vtkSetClampMacro(Level, int, -1, 16);
  vtkGetMacro(Level, int);
  ///@}

protected:
  vtkBaseSurfaceTwist() = default;
  ~vtkBaseSurfaceTwist() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double HandlePoint[3] = { 0.0, 0.0, 0.0 };
  double Angle = 0.0;
  double Radius = 1.0;
  double Falloff = 0.7;
  int Level = -1;
  double Axis[3] = { 0.0, 0.0, 0.0 };

private:
  vtkBaseSurfaceTwist(const vtkBaseSurfaceTwist&) = delete;
  void operator=(const vtkBaseSurfaceTwist&) = delete;
};

#endif
