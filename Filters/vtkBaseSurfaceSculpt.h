/**
 * @class   vtkBaseSurfaceSculpt
 * @brief   bends a base surface along a stroke, at the hierarchy level that matches its width
 *
 * vtkBaseSurfaceSculpt pushes the base surface along a stroke drawn on (or near) it: every
 * stroke point moves by Strength along the surface normal there, or by its own vector when the
 * stroke has a point array `Displacement`. The displacement is solved in the least-squares
 * sense on a lattice Level halvings coarser than the base lattice and refined exactly back onto
 * it (hierarchical editing): the coarser the level, the wider the swath the stroke bends, and
 * the change is exactly zero beyond its support. With Level = -1 (the default) the level is the
 * one whose spacing best matches Width, as Xiao et al. do. Both ends of the stroke ramp up
 * smoothly over EndFalloff of its length. Map the detail onto the output with
 * vtkGeometricDetailMapping.
 *
 * Input port 0: a base surface lattice. Input port 1: the stroke, a vtkPolyData whose points,
 * in order, are the polyline; with a point array `UV` they are taken at those parameters,
 * otherwise each is projected onto the base surface.
 * Output: the sculpted lattice (same shape), field data `SculptLevel` (the coarsening used).
 *
 * Split over processes (vtkPointDetailAlgorithm): the lattice and the other small inputs are
 * shared from the first process that has them, and every process computes the same lattice.
 *
 * @sa vtkBaseSurfaceDirectFFD vtkGeometricDetailMapping
 */
#ifndef vtkBaseSurfaceSculpt_h
#define vtkBaseSurfaceSculpt_h

#include "PointDetailFiltersModule.h"

#include "vtkPointDetailAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkBaseSurfaceSculpt : public vtkPointDetailAlgorithm
{
public:
  static vtkBaseSurfaceSculpt* New();
  vtkTypeMacro(vtkBaseSurfaceSculpt, vtkPointDetailAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The stroke (input port 1).
   */
  void SetStrokeConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetStrokeData(vtkDataObject* stroke) { this->SetInputData(1, stroke); }

  ///@{
  /**
   * How far the stroke pushes the surface along its normal (negative: inwards), in the
   * surface's units, when the stroke has no `Displacement` array. Default 0.1.
   */
  vtkSetMacro(Strength, double);
  vtkGetMacro(Strength, double);
  ///@}

  ///@{
  /**
   * Width of the swath the stroke bends, in the surface's units; it chooses the level when
   * Level is -1. Default 0.2.
   */
  vtkSetMacro(Width, double);
  vtkGetMacro(Width, double);
  ///@}

  ///@{
  /**
   * Halvings of the base lattice the stroke is solved on; -1 (default) chooses it from Width.
   */
  vtkSetClampMacro(Level, int, -1, 16);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /**
   * Fraction of the stroke's length over which each end ramps up (0 to 0.5). Default 0.2.
   */
  vtkSetClampMacro(EndFalloff, double, 0.0, 0.5);
  vtkGetMacro(EndFalloff, double);
  ///@}

protected:
  vtkBaseSurfaceSculpt();
  ~vtkBaseSurfaceSculpt() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Strength = 0.1;
  double Width = 0.2;
  int Level = -1;
  double EndFalloff = 0.2;

private:
  vtkBaseSurfaceSculpt(const vtkBaseSurfaceSculpt&) = delete;
  void operator=(const vtkBaseSurfaceSculpt&) = delete;
};

#endif
