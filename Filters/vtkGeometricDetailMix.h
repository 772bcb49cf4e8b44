/**
 * @class   vtkGeometricDetailMix
 * @brief   places a weighted combination of the details of two sources on one target
 *
 * vtkGeometricDetailMix is detail mixing (Xiao et al. 2007, section 5). The three patches come
 * parameterized onto the unit square; each gets a base surface of NumberOfLevels levels. At
 * each target point's foot point (u, v) on the target's base N~, both sources' details (read
 * at (u, v) over their own samples, each scaled by its DetailScale, or with 0 by the ratio of
 * its base surface's size to N~'s) are combined,
 *
 *     q = N~(u,v) + Weight w_1 D_1(u,v) + (1 - Weight) w_2 D_2(u,v),
 *
 * in N~'s frame. The target keeps its own sampling and shape; its own detail gives way to the
 * mix.
 *
 * Input port 0: the target patch with `UV`. Input ports 1 and 2: the two sources with `UV`.
 * Output port 0: the target's points with the mixed detail: point arrays `UV` (the foot
 * points), `Detail` (as placed), `FirstDetail` and `SecondDetail` (each scaled), `Normals`;
 * field data `FirstDetailScale` and `SecondDetailScale`. Output port 1: the target's base
 * surface lattice.
 *
 * @sa vtkGeometricDetailTransfer vtkGeometricDetailBlend
 */
#ifndef vtkGeometricDetailMix_h
#define vtkGeometricDetailMix_h

#include "PointDetailFiltersModule.h"

#include "vtkPointDetailAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkGeometricDetailMix : public vtkPointDetailAlgorithm
{
public:
  static vtkGeometricDetailMix* New();
  vtkTypeMacro(vtkGeometricDetailMix, vtkPointDetailAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The two sources (input ports 1 and 2).
   */
  void SetFirstSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetFirstSourceData(vtkDataObject* source) { this->SetInputData(1, source); }
  void SetSecondSourceConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(2, output);
  }
  void SetSecondSourceData(vtkDataObject* source) { this->SetInputData(2, source); }

  ///@{
  /**
   * Levels of the base surfaces (default 4) and spans of their coarsest level (default 2).
   */
  vtkSetClampMacro(NumberOfLevels, int, 1, 12);
  vtkGetMacro(NumberOfLevels, int);
  vtkSetClampMacro(InitialLatticeSize, int, 1, 64);
  vtkGetMacro(InitialLatticeSize, int);
  ///@}

  ///@{
  /**
   * Smoothing of the three base surfaces (vtkMultilevelBSplineSurface::Smoothing), >= 0, alike so
   * that a patch's detail moved onto itself gives it back. Default 0.02
   * (pointdetail::DefaultTransferSmoothing): at 3 levels a bump of a sixth of a span moves with
   * 0.87 of its height (0.71 at Smoothing 0, where the source's base keeps its local mean) and a
   * wave of 8 spans stays in the bases but for 0.5%.
   */
  vtkSetClampMacro(Smoothing, double, 0.0, 1e6);
  vtkGetMacro(Smoothing, double);
  ///@}

  ///@{
  /**
   * The share of the first source's detail, in [0, 1]. Default 0.5.
   */
  vtkSetClampMacro(Weight, double, 0.0, 1.0);
  vtkGetMacro(Weight, double);
  ///@}

  ///@{
  /**
   * w_1 and w_2; 0 (the default) chooses each from the base surfaces' sizes.
   */
  vtkSetClampMacro(FirstDetailScale, double, 0.0, 1e6);
  vtkGetMacro(FirstDetailScale, double);
  vtkSetClampMacro(SecondDetailScale, double, 0.0, 1e6);
  vtkGetMacro(SecondDetailScale, double);
  ///@}

protected:
  vtkGeometricDetailMix();
  ~vtkGeometricDetailMix() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfLevels = 4;
  int InitialLatticeSize = 2;
  double Smoothing; // pointdetail::DefaultTransferSmoothing
  double Weight = 0.5;
  double FirstDetailScale = 0.0;
  double SecondDetailScale = 0.0;

private:
  vtkGeometricDetailMix(const vtkGeometricDetailMix&) = delete;
  void operator=(const vtkGeometricDetailMix&) = delete;
};

#endif
