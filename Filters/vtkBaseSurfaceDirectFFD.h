/**
 * @class   vtkBaseSurfaceDirectFFD
 * @brief   moves base surface points exactly to targets by the minimum change of the lattice
 *
 * vtkBaseSurfaceDirectFFD is direct manipulation of free-form deformation (Hsu, Hughes &
 * Kaufman 1992) on a base surface lattice: surface points, given by their (u,v), must go to
 * target positions. The control points change by the minimum-norm solution of B dP = dQ, so the
 * edited base surface passes exactly through every target and the lattice moves as little as it
 * can. Map the detail onto the output with vtkGeometricDetailMapping to carry it along.
 *
 * Input port 0: a base surface lattice (output 0 of vtkMultilevelBSplineSurface).
 * Input port 1: the constraints, a vtkPolyData whose points are the targets and whose point
 * array `UV` (2 components) says which surface point goes there. A point whose optional point
 * array `Pinned` is non-zero keeps its surface point where it is (its position is ignored).
 *
 * Output: the lattice with its control points moved (same shape and field data), and field
 * data `MaximumConstraintError`, the largest distance between a constrained surface point and
 * its target after the edit.
 *
 * The update fails with a message when there is no constraint, a constraint lies outside the
 * parameter domain or is not finite, or constraints contradict each other.
 *
 * Split over processes (vtkPointDetailAlgorithm): the lattice and the other small inputs are
 * shared from the first process that has them, and every process computes the same lattice.
 *
 * @sa vtkGeometricDetailMapping vtkMultilevelBSplineSurface
 */
#ifndef vtkBaseSurfaceDirectFFD_h
#define vtkBaseSurfaceDirectFFD_h

#include "PointDetailFiltersModule.h"

#include "vtkPointDetailAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkBaseSurfaceDirectFFD : public vtkPointDetailAlgorithm
{
public:
  static vtkBaseSurfaceDirectFFD* New();
  vtkTypeMacro(vtkBaseSurfaceDirectFFD, vtkPointDetailAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The constraints (input port 1).
   */
  void SetConstraintsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetConstraintsData(vtkDataObject* constraints) { this->SetInputData(1, constraints); }

protected:
  vtkBaseSurfaceDirectFFD();
  ~vtkBaseSurfaceDirectFFD() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkBaseSurfaceDirectFFD(const vtkBaseSurfaceDirectFFD&) = delete;
  void operator=(const vtkBaseSurfaceDirectFFD&) = delete;
};

#endif
