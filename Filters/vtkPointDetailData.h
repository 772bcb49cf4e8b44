// PointDetail filters: the translation between VTK data and the core's plain arrays, shared by
// all the stage filters (private to the module).
//
// Also the lattice polydata of the data contract between stages; its array names are
// vtkPointDetailArrays' (public, for the application and Python too).
#ifndef vtkPointDetailData_h
#define vtkPointDetailData_h

#include "BSplineLattice.h"
#include "BlendingFunction.h"
#include "Progress.h"
#include "Types.h"
#include "VectorView.h"
#include "vtkPointDetailArrays.h"

#include <vtkSmartPointer.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

class vtkAbstractArray;
class vtkAlgorithm;
class vtkDetailBeltAlgorithm;
class vtkDataArray;
class vtkDataObject;
class vtkDataSetAttributes;
class vtkPointSet;
class vtkPoints;
class vtkPolyData;

namespace vtkPointDetailData
{

/// Copies the points into `points`; false with a message when there are none or one is NaN
/// or infinite.
bool ReadPoints(vtkPointSet* input, pointdetail::Points3& points, std::string& error);

/// Reads a point-data array of `components` components (2 or 3) by name; false with a message
/// when it is missing, has the wrong size, or holds a non-finite value.
bool ReadVectors(vtkDataSetAttributes* data, const char* name, vtkIdType count,
  pointdetail::Points2& values, std::string& error);
bool ReadVectors(vtkDataSetAttributes* data, const char* name, vtkIdType count,
  pointdetail::Points3& values, std::string& error);

/// A view of the point-data array `name`, checked as ReadVectors checks it: of the array's own
/// values when it holds doubles (no copy: the array must outlive the view), else of a converted
/// copy kept in `copy`.
bool ViewVectors(vtkDataSetAttributes* data, const char* name, vtkIdType count,
  pointdetail::PointsView2& view, pointdetail::Points2& copy, std::string& error);
bool ViewVectors(vtkDataSetAttributes* data, const char* name, vtkIdType count,
  pointdetail::PointsView3& view, pointdetail::Points3& copy, std::string& error);

/// The point normals of a data set ("Normals" or the active normals), empty if none.
bool ReadNormals(vtkPointSet* input, pointdetail::Points3& normals, std::string& error);

vtkSmartPointer<vtkDataArray> MakeArray(const char* name, const pointdetail::Points2& values);
vtkSmartPointer<vtkDataArray> MakeArray(const char* name, const pointdetail::Points3& values);
vtkSmartPointer<vtkDataArray> MakeFloatArray(const char* name, const pointdetail::Points3& values);

/// `points` as vtkPoints (double precision).
vtkSmartPointer<vtkPoints> MakePoints(const pointdetail::Points3& points);

/// Replaces the points of `output` by `points` (double precision).
void WritePoints(vtkPointSet* output, const pointdetail::Points3& points);

/// Reads a point array as a mask (1 where any component is non-zero); false with a message when
/// it is missing, has the wrong size, or holds a NaN.
bool ReadMask(vtkDataSetAttributes* data, const char* name, vtkIdType count,
  std::vector<char>& mask, std::string& error);

/// Copies the points `ids` of `input`, in that order, into `output` with all their point data,
/// and the cells (verts, lines, polys, strips) whose points are all among them, renumbered,
/// with their cell data. Returns the number of cells kept.
vtkIdType ExtractPoints(vtkPolyData* input, const pointdetail::IndexList& ids, vtkPolyData* output);

/// A copy of `ids` (a patch's OriginalIds) named SourceOriginalIds: the ids of points that came
/// from another model, which nothing may take for ids in the model they go to.
vtkSmartPointer<vtkAbstractArray> AsSourceOriginalIds(vtkAbstractArray* ids);

/// The polygons of `data` as triangles (fans of each polygon).
std::vector<std::array<pointdetail::Index, 3>> FaceTriangles(vtkPolyData* data);

/// Replaces the vertex cells of `output` by one vertex per point (to render a point cloud).
void AddVertexCells(vtkPolyData* output);

/// Reads a lattice polydata (control points, field data LatticeDimensions and ParameterBounds).
bool ReadLattice(vtkPolyData* input, pointdetail::BSplineLattice& lattice, std::string& error);

/// Writes `lattice` as polydata: control point (i,j) is point i + j nu, the control net as quads.
void WriteLattice(const pointdetail::BSplineLattice& lattice, vtkPolyData* output);

/// Writes only the control points of `lattice` into an existing lattice polydata of its shape.
void UpdateLatticePoints(const pointdetail::BSplineLattice& lattice, vtkPolyData* output);

/// The parameter of the base surface point nearest to `handle` (an editing operator's handle);
/// false with a message when the handle is not finite or lies farther than `radius` from the
/// base surface (it is not on the patch).
bool FindHandle(const pointdetail::BSplineLattice& lattice, const double handle[3], double radius,
  pointdetail::Vector2& uv, std::string& error);

/// The hierarchy level an operator edits at: `level` when set (>= 0), else the one whose spacing
/// matches `band` (the falloff band or stroke width; 0 when that is not a positive number, whose
/// error the operator reports).
int EditLevel(const pointdetail::BSplineLattice& lattice, int level, double band);

/// The output of an operator that edits a lattice at a handle: `input` with the control points
/// of `edited` and field data `HandleUV` and `EditLevel` (the coarsening the edit was made at).
void WriteEditedLattice(vtkPolyData* input, const pointdetail::BSplineLattice& edited,
  const pointdetail::Vector2& handle, int level, vtkPolyData* output);

/// The blending function of a filter's transition belt (its regions). Throws Error on regions
/// without a belt between them.
pointdetail::BlendingFunction MakeBelt(vtkDetailBeltAlgorithm* filter);

/// Records `count` as the field data FilePointCount of `output`.
void RecordFilePointCount(vtkDataObject* output, vtkIdType count);

/// A core progress function that forwards to the algorithm's progress events and stops the
/// computation (by throwing pointdetail::Cancelled) when the algorithm's AbortExecute is set.
pointdetail::ProgressFunction MakeProgress(
  vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0);

/// Runs `work`, a call into the core from `algorithm`'s RequestData: true when it returns. A core
/// error (any std::exception) is reported as the algorithm's error and gives false; so does a
/// cancellation (pointdetail::Cancelled, thrown by MakeProgress's function on AbortExecute),
/// silently: the user asked for it; AbortExecute is then cleared, so that the next update runs.
bool CallCore(vtkAlgorithm* algorithm, const std::function<void()>& work);

} // namespace vtkPointDetailData

#endif
