/**
 * @class   vtkGeometricDetailMapping
 * @brief   puts geometric detail back onto a base surface
 *
 * vtkGeometricDetailMapping moves every point of input 0 to
 *
 *     p' = f'(u,v) + w (r f'_u(u,v) + s f'_v(u,v) + t n'(u,v)),
 *
 * where f' is the base surface of input 1 (the lattice the detail was extracted over, an
 * edited copy of it, or another surface's lattice over the same parameter domain), (r,s,t) the
 * point's `Detail` and w the DetailScale. With w = 1 and the original lattice, the points come
 * back exactly; with an edited lattice, the detail follows the edit.
 *
 * Normals: when input 0 has `DetailNormal` (written by vtkGeometricDetailExtraction for inputs
 * with normals), each point's normal is carried as a covector of the local frame, n_p' =
 * [f'_u f'_v n']^-T c, which is the normal of the deformed detailed surface to first order;
 * otherwise it is the base surface's normal. Output normals are unit vectors.
 *
 * Incremental update: an interactive edit moves a few control points. When only the lattice's
 * points changed since the last update (same shape, same input 0), only the points whose 4 x 4
 * support contains a moved control point are recomputed, and written in place into the output
 * arrays of the previous update (which are kept); the field data `UpdatedPointCount` says how
 * many were.
 *
 * Input port 0: vtkPolyData with point arrays `UV` (2 components) and `Detail` (3).
 * Input port 1: a base surface lattice.
 * Output: input 0 with the mapped points and `Normals`.
 *
 * Split over processes (vtkPointDetailAlgorithm): each process maps its own points; the lattice
 * is shared from the first process that has it.
 *
 * @sa vtkGeometricDetailExtraction vtkMultilevelBSplineSurface
 */
#ifndef vtkGeometricDetailMapping_h
#define vtkGeometricDetailMapping_h

#include "PointDetailFiltersModule.h"

#include "vtkPointDetailAlgorithm.h"

#include <memory>

class POINTDETAILFILTERS_EXPORT vtkGeometricDetailMapping : public vtkPointDetailAlgorithm
{
public:
  static vtkGeometricDetailMapping* New();
  vtkTypeMacro(vtkGeometricDetailMapping, vtkPointDetailAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Sets the base surface lattice (input port 1).
   */
  void SetLatticeConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetLatticeData(vtkDataObject* lattice) { this->SetInputData(1, lattice); }

  ///@{
  /**
   * Scale w of the detail: 0 gives the base surface, 1 the detail as extracted, larger values
   * exaggerate it. Default 1.
   */
  vtkSetMacro(DetailScale, double);
  vtkGetMacro(DetailScale, double);
  ///@}

  ///@{
  /**
   * Recompute only the points an edit of the lattice's control points moves. Default on.
   */
  vtkSetMacro(IncrementalUpdate, bool);
  vtkGetMacro(IncrementalUpdate, bool);
  vtkBooleanMacro(IncrementalUpdate, bool);
  ///@}

protected:
  vtkGeometricDetailMapping();
  ~vtkGeometricDetailMapping() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double DetailScale = 1.0;
  bool IncrementalUpdate = true;

private:
  vtkGeometricDetailMapping(const vtkGeometricDetailMapping&) = delete;
  void operator=(const vtkGeometricDetailMapping&) = delete;

  struct Cache;
  std::unique_ptr<Cache> Cached;
};

#endif
