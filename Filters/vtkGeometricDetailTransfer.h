/**
 * @class   vtkGeometricDetailTransfer
 * @brief   transfers the geometric detail of a source patch onto a target patch
 *
 * vtkGeometricDetailTransfer is the detail transfer of Xiao et al. (2007, section 5) as one
 * filter. Both patches come parameterized onto the unit square (vtkMeshlessParameterization).
 * Their base surfaces M~ and N~ are fitted with NumberOfLevels levels: what is finer than
 * those levels is the detail that moves (multiresolution: fewer levels carry the medium
 * frequencies too, more levels only the finest, the target keeping its own shape at the
 * coarser scales). Every source point's detail (u, v, r, s, t) over M~ lands on N~ at the same
 * (u, v):
 *
 *     q = N~(u,v) + w (r N~_u + s N~_v + t n~),
 *
 * w = DetailScale, or with DetailScale 0 (the default) sqrt(area N~ / area M~), the ratio of
 * the base surfaces' sizes. Both bases are least-squares fits smoothed alike (Smoothing): each a
 * low-pass of its patch at its levels, so that a bump narrower than a span moves whole. The
 * result resamples the target with the source's samples.
 *
 * Feature pairs (input ports 2 and 3, the same number of points, paired in order) warp where
 * the detail lands so that each source feature lands on its target feature's (u, v), smoothly
 * elsewhere and keeping the square's border; a warp that would fold the domain over fails with
 * a message. A feature point stands for the nearest patch point (on the source, for that point's
 * foot point on its base surface, where its detail lies) and must lie within FeatureTolerance
 * (a fraction of the patch's diagonal) of the patch.
 *
 * With UseBelt, the detail placed is (1 - F) D_N + F w D_M, D_N the target's own detail and F
 * the C1 blending function of the regions (vtkDetailBeltAlgorithm: rectangles or disks),
 * so that the transferred region meets the rest of the target without a seam.
 *
 * Input port 0: the source patch with `UV` (and normals, then carried). Input port 1: the
 * target patch with `UV`. Input ports 2 and 3 (optional): source and target feature points.
 *
 * Output port 0: one point per source point, on the target: point arrays `UV`, `Detail` (as
 * placed), `SourceDetail`, `TargetDetail`, `BlendWeight`, `Normals`, and every array of the
 * source's own (a scan's `Colors`, `Intensity`, `Classification`...: its points carry them
 * over), the source's `OriginalIds` as `SourceOriginalIds`; the target's field data, and
 * `DetailScale` (w used) and `SmallestWarpJacobian`.
 * Output port 1: the target's base surface lattice N~.
 *
 * @sa vtkMeshlessParameterization vtkGeometricDetailBlend vtkGeometricDetailMapping
 */
#ifndef vtkGeometricDetailTransfer_h
#define vtkGeometricDetailTransfer_h

#include "PointDetailFiltersModule.h"

#include "vtkDetailBeltAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkGeometricDetailTransfer : public vtkDetailBeltAlgorithm
{
public:
  static vtkGeometricDetailTransfer* New();
  vtkTypeMacro(vtkGeometricDetailTransfer, vtkDetailBeltAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The target patch (input port 1) and the optional feature points (ports 2 and 3).
   */
  void SetTargetConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTargetData(vtkDataObject* target) { this->SetInputData(1, target); }
  void SetSourceFeaturesData(vtkDataObject* points) { this->SetInputData(2, points); }
  void SetSourceFeaturesConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(2, output);
  }
  void SetTargetFeaturesData(vtkDataObject* points) { this->SetInputData(3, points); }
  void SetTargetFeaturesConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(3, output);
  }

  ///@{
  /**
   * Levels of both base surfaces (1 to 12, default 4) and spans of their coarsest level
   * (default 2).
   */
  vtkSetClampMacro(NumberOfLevels, int, 1, 12);
  vtkGetMacro(NumberOfLevels, int);
  vtkSetClampMacro(InitialLatticeSize, int, 1, 64);
  vtkGetMacro(InitialLatticeSize, int);
  ///@}

  ///@{
  /**
   * Smoothing of both base surfaces (vtkMultilevelBSplineSurface::Smoothing), >= 0, alike so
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
   * w; 0 (the default) chooses sqrt(area N~ / area M~).
   */
  vtkSetClampMacro(DetailScale, double, 0.0, 1e6);
  vtkGetMacro(DetailScale, double);
  ///@}

  ///@{
  /**
   * How far (a fraction of the patch's bounding box diagonal) a feature point may lie from its
   * patch. Default 0.05.
   */
  vtkSetClampMacro(FeatureTolerance, double, 0.0, 1.0);
  vtkGetMacro(FeatureTolerance, double);
  ///@}

  ///@{
  /**
   * Blend into the target's own detail across a transition belt. Default off.
   */
  vtkSetMacro(UseBelt, bool);
  vtkGetMacro(UseBelt, bool);
  vtkBooleanMacro(UseBelt, bool);
  ///@}

protected:
  vtkGeometricDetailTransfer();
  ~vtkGeometricDetailTransfer() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfLevels = 4;
  int InitialLatticeSize = 2;
  double Smoothing; // pointdetail::DefaultTransferSmoothing
  double DetailScale = 0.0;
  double FeatureTolerance = 0.05;
  bool UseBelt = false;

private:
  vtkGeometricDetailTransfer(const vtkGeometricDetailTransfer&) = delete;
  void operator=(const vtkGeometricDetailTransfer&) = delete;
};

#endif
