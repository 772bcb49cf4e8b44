/**
 * @class   vtkBaseSurfaceStretch
 * @brief   moves a handle on a base surface, the surrounding surface following smoothly
 *
 * vtkBaseSurfaceStretch translates the base surface at a handle: by the full Move out to
 * (1 - Falloff) Radius from the handle, then by a share falling to zero at Radius with a C1
 * profile. With a path (input port 1, points in order, the first where the handle starts), the
 * handle is dragged along it instead, step by step. Map the detail onto the output with
 * vtkGeometricDetailMapping.
 *
 * Input port 0: a base surface lattice. Input port 1 (optional): the path.
 * Output: the stretched lattice (same shape), field data `HandleUV` and `EditLevel` (the level
 * used). Nothing beyond Radius plus two spans of that level moves.
 *
 * Split over processes (vtkPointDetailAlgorithm): the lattice and the other small inputs are
 * shared from the first process that has them, and every process computes the same lattice.
 *
 * @sa vtkBaseSurfaceTwist vtkGeometricDetailMapping
 */
#ifndef vtkBaseSurfaceStretch_h
#define vtkBaseSurfaceStretch_h

#include "PointDetailFiltersModule.h"

#include "vtkPointDetailAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkBaseSurfaceStretch : public vtkPointDetailAlgorithm
{
public:
  static vtkBaseSurfaceStretch* New();
  vtkTypeMacro(vtkBaseSurfaceStretch, vtkPointDetailAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The optional path (input port 1).
   */
  void SetPathConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetPathData(vtkDataObject* path) { this->SetInputData(1, path); }

  ///@{
  /**
   * The handle, in space; the nearest base surface point is used. Default (0, 0, 0).
   */
  vtkSetVector3Macro(HandlePoint, double);
  vtkGetVector3Macro(HandlePoint, double);
  ///@}

  ///@{
  /**
   * How the handle moves when there is no path. Default (0, 0, 0).
   */
  vtkSetVector3Macro(Move, double);
  vtkGetVector3Macro(Move, double);
  ///@}

  ///@{
  /**
   * Radius of the region that follows (positive) and the fraction of it over which the motion
   * fades (0 to 1]. Defaults 1 and 0.7.
   */
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  vtkSetMacro(Falloff, double);
  vtkGetMacro(Falloff, double);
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
  vtkBaseSurfaceStretch();
  ~vtkBaseSurfaceStretch() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double HandlePoint[3] = { 0.0, 0.0, 0.0 };
  double Move[3] = { 0.0, 0.0, 0.0 };
  double Radius = 1.0;
  double Falloff = 0.7;
  int Level = -1;

private:
  vtkBaseSurfaceStretch(const vtkBaseSurfaceStretch&) = delete;
  void operator=(const vtkBaseSurfaceStretch&) = delete;
};

#endif
