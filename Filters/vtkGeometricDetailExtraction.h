/**
 * @class   vtkGeometricDetailExtraction
 * @brief   expresses every point as local affine coordinates over a base surface
 *
 * vtkGeometricDetailExtraction computes, for every point p of input 0, its geometric detail
 * over the base surface f of input 1: the coordinates (r, s, t) with
 *
 *     p = f(u,v) + r f_u(u,v) + s f_v(u,v) + t n(u,v),
 *
 * n the unit normal f_u x f_v / |f_u x f_v|, solved as a 3 x 3 system so that the point is
 * reproduced exactly (the frame is not orthonormal). vtkGeometricDetailMapping puts the detail
 * back onto this or any other base surface.
 *
 * With ProjectToBaseSurface (the default), (u,v) is first moved from the parameterization's
 * value to the point's foot point on the base surface, so that the detail is a height over
 * the base (r = s = 0 wherever the projection converges). This keeps the detail small and
 * independent of how degenerate the frame is near the rectangle's corners, which is what makes
 * it survive large edits of a coarse base: a base scaled twice its size carries every point at
 * its height. The foot point may leave the parameter domain by up to DomainMargin spans, where
 * the base surface is continued by its border polynomials; a point whose foot point lies
 * further out keeps a tangential part, and the filter warns and counts it.
 *
 * Input port 0: vtkPolyData with a 2-component point array `UV`; optional point normals,
 * which are then carried through mapping.
 * Input port 1: a base surface lattice (output 0 of vtkMultilevelBSplineSurface).
 *
 * Output: input 0 with point arrays
 * - `Detail` (3 doubles): (r, s, t);
 * - `UV`: the parameter the detail refers to (the foot point with ProjectToBaseSurface);
 * - `ParameterUV`: the input `UV`, kept;
 * - `DetailNormal` (3 doubles, when the input has normals): the normal in the frame's dual
 *   basis, [f_u f_v n]^T n_p, from which mapping rebuilds the normal of the detailed surface;
 * and field data `MaximumTangentialOffset` (largest |r f_u + s f_v|), `TangentialPoints` (the
 * points whose foot point was not reached) and `DegenerateFrames`.
 *
 * Split over processes (vtkPointDetailAlgorithm): each process extracts its own points; the
 * lattice is shared from the first process that has it.
 *
 * @sa vtkMultilevelBSplineSurface vtkGeometricDetailMapping
 */
#ifndef vtkGeometricDetailExtraction_h
#define vtkGeometricDetailExtraction_h

#include "PointDetailFiltersModule.h"

#include "vtkPointDetailAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkGeometricDetailExtraction : public vtkPointDetailAlgorithm
{
public:
  static vtkGeometricDetailExtraction* New();
  vtkTypeMacro(vtkGeometricDetailExtraction, vtkPointDetailAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Sets the base surface lattice (input port 1).
   */
  void SetLatticeConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetLatticeData(vtkDataObject* lattice) { this->SetInputData(1, lattice); }

  ///@{
  /**
   * Move each point's parameter to its foot point on the base surface. Default on.
   */
  vtkSetMacro(ProjectToBaseSurface, bool);
  vtkGetMacro(ProjectToBaseSurface, bool);
  vtkBooleanMacro(ProjectToBaseSurface, bool);
  ///@}

  ///@{
  /**
   * How far, in lattice spans, a foot point may lie outside the parameter domain. Default 2:
   * over 57 patches of CGAL's sample meshes (77,333 points) it holds every foot point of a
   * least-squares base, where 0.5 left 3 points short at two levels, and 510 of MBA's.
   */
  vtkSetClampMacro(DomainMargin, double, 0.0, 4.0);
  vtkGetMacro(DomainMargin, double);
  ///@}

protected:
  vtkGeometricDetailExtraction();
  ~vtkGeometricDetailExtraction() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool ProjectToBaseSurface = true;
  double DomainMargin = 2.0;

private:
  vtkGeometricDetailExtraction(const vtkGeometricDetailExtraction&) = delete;
  void operator=(const vtkGeometricDetailExtraction&) = delete;
};

#endif
