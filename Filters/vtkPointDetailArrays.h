/**
 * @class   vtkPointDetailArrays
 * @brief   the names of the arrays the PointDetail filters read and write
 *
 * The data contract between the stages, in one place for the filters, the application and
 * Python (`pointdetail.vtkPointDetailArrays.UVName()`), as VTK names its own
 * (vtkDataSetAttributes::GhostArrayName()).
 *
 * Point data of a patch: UV (its parameters on the rectangle), ParameterUV (the parameters the
 * detail was extracted at), Detail (the local affine coordinates r, s, t), DetailNormal (the
 * normal's, when the input had normals), BoundaryIndex (a loop point's position in the loop, -1
 * elsewhere), OriginalIds (the point's id in the model it was cut from), Simplified (1 for the
 * solved subset of a hybrid parameterization), Normals.
 *
 * Field data: LatticeDimensions and ParameterBounds of a lattice; FaceCornerIds of a patch
 * split over processes whose reconstructed faces join points of several (the OriginalIds of
 * their corners, 3 per face); SurfaceReconstructed of a point cloud's patch (1 when its polygons
 * were reconstructed through its points); FilePointCount of a point set read from a file (its
 * number of points, against which pieces split over processes are checked).
 *
 * Outputs of single stages: BlendWeight (point data of a blend or transfer: 0 the target's
 * detail, 1 the source's), Inserted (point data of a resampling: 1 for a new sample),
 * InsertedPoints and ThinnedPoints (its field data), CoveredHostPoints (field data of a paste).
 */
#ifndef vtkPointDetailArrays_h
#define vtkPointDetailArrays_h

#include "PointDetailFiltersModule.h"

#include <vtkObject.h>

class POINTDETAILFILTERS_EXPORT vtkPointDetailArrays : public vtkObject
{
public:
  static vtkPointDetailArrays* New();
  vtkTypeMacro(vtkPointDetailArrays, vtkObject);

  // point data
  static const char* UVName() { return "UV"; }
  static const char* ParameterUVName() { return "ParameterUV"; }
  static const char* DetailName() { return "Detail"; }
  static const char* DetailNormalName() { return "DetailNormal"; }
  static const char* BoundaryIndexName() { return "BoundaryIndex"; }
  static const char* OriginalIdsName() { return "OriginalIds"; }
  static const char* SimplifiedName() { return "Simplified"; }
  static const char* NormalsName() { return "Normals"; }
  // field data
  static const char* LatticeDimensionsName() { return "LatticeDimensions"; }
  static const char* ParameterBoundsName() { return "ParameterBounds"; }
  static const char* FaceCornerIdsName() { return "FaceCornerIds"; }
  static const char* SurfaceReconstructedName() { return "SurfaceReconstructed"; }
  static const char* FilePointCountName() { return "FilePointCount"; }
  // outputs of single stages: the blend's weight per point (vtkGeometricDetailBlend,
  // vtkGeometricDetailTransfer), the resampling's new samples and their counts
  // (vtkDetailResample), the host points a pasted patch covers (vtkPatchPaste)
  static const char* BlendWeightName() { return "BlendWeight"; }
  static const char* InsertedName() { return "Inserted"; }
  static const char* InsertedPointsName() { return "InsertedPoints"; }
  static const char* ThinnedPointsName() { return "ThinnedPoints"; }
  static const char* CoveredHostPointsName() { return "CoveredHostPoints"; }

protected:
  vtkPointDetailArrays() = default;
  ~vtkPointDetailArrays() override = default;

private:
  vtkPointDetailArrays(const vtkPointDetailArrays&) = delete;
  void operator=(const vtkPointDetailArrays&) = delete;
};

#endif
