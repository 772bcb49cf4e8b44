/**
 * @class   vtkDetailResample
 * @brief   fills the holes a stretching edit opens, and thins where it piles samples up
 *
 * vtkDetailResample resamples a detailed patch after its base surface was edited, in the
 * parameter domain and only where the base surface changed (the points carried by a control
 * point that differs between the two lattices). Where the edit stretched the surface, the
 * Delaunay triangulation of the parameters is refined: an edge longer on the deformed surface
 * than InsertionRatio times the original sampling's local edge length gets a new sample at its
 * middle, its parameter, detail and every other point array interpolated from the edge's ends.
 * Where the edit compressed the surface, a point closer to a kept one than ThinningRatio times
 * its original nearest-neighbour distance is dropped.
 *
 * The original points that are kept keep their identity: `InputIds` gives each output point's
 * index in the input (-1 for an inserted sample), so mapping them onto the original lattice
 * undoes the edit exactly.
 *
 * Input port 0: the patch with `UV` and `Detail` (and `DetailNormal`), as from
 * vtkGeometricDetailExtraction. Input port 1: the lattice before the edit. Input port 2: the
 * lattice after it.
 *
 * Output: the resampled patch on the deformed base surface (points and `Normals`), with all the
 * input's point arrays (interpolated for inserted samples; those VTK does not interpolate, ids,
 * taken from the input point that weighs most; `OriginalIds` and `BoundaryIndex` are -1 there),
 * point arrays `InputIds` and `Inserted` (1 for inserted samples), and field data `InsertedPoints`,
 * `ThinnedPoints` and `DeformedRegionPoints`.
 *
 * @sa vtkGeometricDetailMapping vtkBaseSurfaceStretch
 */
#ifndef vtkDetailResample_h
#define vtkDetailResample_h

#include "PointDetailFiltersModule.h"

#include "vtkPointDetailAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkDetailResample : public vtkPointDetailAlgorithm
{
public:
  static vtkDetailResample* New();
  vtkTypeMacro(vtkDetailResample, vtkPointDetailAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The lattice before the edit (input port 1) and after it (input port 2).
   */
  void SetOriginalLatticeConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }
  void SetOriginalLatticeData(vtkDataObject* lattice) { this->SetInputData(1, lattice); }
  void SetDeformedLatticeConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(2, output);
  }
  void SetDeformedLatticeData(vtkDataObject* lattice) { this->SetInputData(2, lattice); }

  ///@{
  /**
   * An edge is split when its deformed length exceeds InsertionRatio times the original local
   * edge length (default 1); points closer than ThinningRatio times their original spacing are
   * thinned (default 0.6, 0 to keep every point).
   */
  vtkSetClampMacro(InsertionRatio, double, 0.5, 100.0);
  vtkGetMacro(InsertionRatio, double);
  vtkSetClampMacro(ThinningRatio, double, 0.0, 0.95);
  vtkGetMacro(ThinningRatio, double);
  ///@}

  ///@{
  /**
   * Refinement passes, each halving the longest edges at most. Default 8.
   */
  vtkSetClampMacro(MaximumPasses, int, 1, 32);
  vtkGetMacro(MaximumPasses, int);
  ///@}

protected:
  vtkDetailResample();
  ~vtkDetailResample() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double InsertionRatio = 1.0;
  double ThinningRatio = 0.6;
  int MaximumPasses = 8;

private:
  vtkDetailResample(const vtkDetailResample&) = delete;
  void operator=(const vtkDetailResample&) = delete;
};

#endif
