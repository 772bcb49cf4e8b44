#include "vtkMeshlessParameterization.h"

#include "Error.h"
#include "FaceOrientation.h"
#include "FaceParameterization.h"
#include "FoldOverCount.h"
#include "MeshlessParameterization.h"
#include "NeighborGraph.h"
#include "NormalEstimation.h"
#include "ParameterUntangling.h"
#include "vtkPointDetailData.h"
#include "vtkPointDetailParallel.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>
#include <unordered_map>

vtkStandardNewMacro(vtkMeshlessParameterization);

vtkMeshlessParameterization::vtkMeshlessParameterization() = default;

vtkMeshlessParameterization::~vtkMeshlessParameterization() = default;

namespace
{
// the output: the input with UV and Simplified, and the field data both modes share
void WriteParameterization(vtkPolyData* input, vtkPolyData* output,
  const pointdetail::MeshlessParameterizationResult& result,
  const std::array<vtkIdType, 4>& cornerIds)
{
  using namespace vtkPointDetailData;
  output->ShallowCopy(input);
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(MakeArray(vtkPointDetailArrays::UVName(), result.UV));
  vtkNew<vtkUnsignedCharArray> simplified;
  simplified->SetName(vtkPointDetailArrays::SimplifiedName());
  simplified->SetNumberOfValues(static_cast<vtkIdType>(result.Simplified.size()));
  for (std::size_t i = 0; i < result.Simplified.size(); ++i)
  {
    simplified->SetValue(
      static_cast<vtkIdType>(i), static_cast<unsigned char>(result.Simplified[i]));
  }
  pd->AddArray(simplified);
  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkIdTypeArray> corners;
  corners->SetName(vtkPointDetailArrays::CornersName());
  for (vtkIdType c : cornerIds)
  {
    corners->InsertNextValue(c);
  }
  fd->AddArray(corners);
  vtkNew<vtkIdTypeArray> solved;
  solved->SetName(vtkPointDetailArrays::SolvedPointCountName());
  solved->InsertNextValue(result.SolvedPointCount);
  fd->AddArray(solved);
}
// True, with the message, when so much stays folded (after the untangling, or in the solved
// points' triangles) that the patch is no disk
bool FoldedOverItself(
  const pointdetail::UntanglingReport& untangled, bool faces, std::string& error)
{
  if (!(untangled.After >
        pointdetail::FoldedPatchFraction * static_cast<double>(untangled.Triangles)))
  {
    return false;
  }
  error = std::to_string(untangled.After) + " of the " + std::to_string(untangled.Triangles) +
    (faces ? " faces" : " triangles of the parameters") +
    " stay folded over: the patch is no disk but overlapping or nested sheets (the two sides of a "
    "thin part, parts "
    "of a model inside one another, like teeth in a mouth); select a smaller patch or move the "
    "seed";
  return true;
}

// A point cloud solved over its triangles (one-to-one over them): the counts of those that
// turn against the normals, where the map is wrong; false, with the message, when they are so
// many that the patch is no disk (counted with the thin ones and those all on the loop).
bool CountTriangulationFolds(const pointdetail::MeshlessParameterizationResult& result,
  pointdetail::UntanglingReport& untangled, std::string& error)
{
  untangled.Triangles = result.TriangleCount;
  untangled.Before = result.InvertedBeforeFlips;
  untangled.After = result.InvertedOrThin;
  if (FoldedOverItself(untangled, false, error))
  {
    return false;
  }
  untangled.After = result.InvertedAfterFlips;
  return true;
}

void WarnTriangulationFolds(vtkObject* self, const pointdetail::UntanglingReport& untangled)
{
  if (untangled.After > 0)
  {
    vtkWarningWithObjectMacro(
      self, << untangled.After << " of the " << untangled.Triangles
            << " triangles of the solved points turn against the normals: the parameters "
               "fold there");
  }
}

// field data FoldedFacesBefore and FoldedFacesAfter
void WriteFoldedCounts(vtkPolyData* output, const pointdetail::UntanglingReport& untangled)
{
  for (const auto& [name, value] :
    { std::pair<const char*, pointdetail::Index>{
        vtkPointDetailArrays::FoldedFacesBeforeName(), untangled.Before },
      { vtkPointDetailArrays::FoldedFacesAfterName(), untangled.After } })
  {
    vtkNew<vtkIdTypeArray> faces;
    faces->SetName(name);
    faces->InsertNextValue(static_cast<vtkIdType>(value));
    output->GetFieldData()->AddArray(faces);
  }
}

// field data SolvedOverFaces (on a mesh, with SolveOverMeshFaces), and the warning when the
// faces could not be solved over
void WarnUnsolved(
  vtkMeshlessParameterization* self, const pointdetail::FaceParameterizationReport& overFaces)
{
  if (!overFaces.Solved)
  {
    vtkWarningWithObjectMacro(
      self, << "the parameters stay the meshless solve's, not solved over the mesh's faces: "
            << overFaces.Why);
  }
}

// field data SolvedOverTriangulation (a point cloud, with SolveOverTriangulation)
void WriteTriangulationSolve(
  vtkPolyData* output, const pointdetail::MeshlessParameterizationResult& result)
{
  vtkNew<vtkIntArray> solved;
  solved->SetName(vtkPointDetailArrays::SolvedOverTriangulationName());
  solved->InsertNextValue(result.SolvedOverTriangulation ? 1 : 0);
  output->GetFieldData()->AddArray(solved);
}

void WriteFaceSolve(vtkPolyData* output, const pointdetail::FaceParameterizationReport& overFaces)
{
  vtkNew<vtkIntArray> solved;
  solved->SetName(vtkPointDetailArrays::SolvedOverFacesName());
  solved->InsertNextValue(overFaces.Solved ? 1 : 0);
  output->GetFieldData()->AddArray(solved);
}

// Untangles a patch split over the processes: the folds are those of the whole patch (its
// faces, or the Delaunay triangles of all the parameters), so the patch is gathered in the order
// of its numbers (small next to the cloud), solved over its faces (solveOverFaces) and untangled
// (untangle) alike everywhere, and each process takes the parameters of its points back. `keys`,
// `points`, `normals`, `uv` and `fixedHere` (as UntangleOverPoints takes them) are this process's
// own points; `localKeys` all its points, whose parameters `localUV` receives.
bool UntangleDistributed(const vtkPointDetailParallel::ControllerGroup& group, vtkPolyData* input,
  int neighbors, const std::vector<std::int64_t>& keys, const pointdetail::Points3& points,
  const pointdetail::Points3& normals, const pointdetail::Points2& uv,
  const std::vector<char>& fixedHere, bool faces, const std::array<double, 4>& bounds,
  const std::vector<std::int64_t>& localKeys, pointdetail::Points2& localUV, bool solveOverFaces,
  bool untangle, pointdetail::FaceParameterizationReport& overFaces,
  pointdetail::UntanglingReport& untangled, std::string& error)
{
  using namespace vtkPointDetailData;
  std::vector<double> sendData; // x y z, nx ny nz, u v, fixed
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    sendData.insert(sendData.end(),
      { points[i].x(), points[i].y(), points[i].z(), normals[i].x(), normals[i].y(), normals[i].z(),
        uv[i].x(), uv[i].y(), double(fixedHere[i]) });
  }
  const pointdetail::KeyedRecords whole = pointdetail::GatherByKey(group, keys, sendData, 9);
  const std::size_t m = whole.Size();
  for (std::size_t k = 1; k < m; ++k)
  {
    if (whole.Keys[k] == whole.Keys[k - 1]) // the same on every process: all stop
    {
      error = std::string("two points of the patch have ") +
        vtkPointDetailArrays::OriginalIdsName() + " " + std::to_string(whole.Keys[k]) +
        ": the ids must be distinct across the processes";
      return false;
    }
  }
  pointdetail::Points3 wholePoints(m), wholeNormals(m);
  pointdetail::Points2 wholeUV(m);
  std::vector<char> wholeFixed(m);
  std::unordered_map<std::int64_t, std::size_t> position;
  for (std::size_t k = 0; k < m; ++k)
  {
    const double* d = whole.Row(k);
    wholePoints[k] = pointdetail::Vector3(d[0], d[1], d[2]);
    wholeNormals[k] = pointdetail::Vector3(d[3], d[4], d[5]);
    wholeUV[k] = pointdetail::Vector2(d[6], d[7]);
    wholeFixed[k] = static_cast<char>(d[8]);
    position[whole.Keys[k]] = k;
  }
  if (faces)
  {
    // every process's faces, by the numbers of their points (each face is on one process)
    vtkDataArray* ids = input->GetNumberOfPoints() > 0
      ? input->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName())
      : nullptr;
    ids = ids || input->GetNumberOfPoints() == 0 ? ids : input->GetPointData()->GetGlobalIds();
    std::vector<std::int64_t> corners;
    for (const auto& t : FaceTriangles(input))
    {
      for (pointdetail::Index v : t)
      {
        corners.push_back(static_cast<std::int64_t>(ids->GetTuple1(static_cast<vtkIdType>(v))));
      }
    }
    // (the faces joining points of several processes, of a surface reconstructed through a
    // point cloud, by the numbers of their corners)
    if (auto* across = vtkIdTypeArray::SafeDownCast(
          input->GetFieldData()->GetArray(vtkPointDetailArrays::FaceCornerIdsName())))
    {
      for (vtkIdType k = 0; k < across->GetNumberOfValues(); ++k)
      {
        corners.push_back(static_cast<std::int64_t>(across->GetValue(k)));
      }
    }
    const std::vector<std::int64_t> allCorners = group.Gather(corners);
    std::vector<std::array<pointdetail::Index, 3>> triangles(allCorners.size() / 3);
    for (std::size_t f = 0; f < triangles.size(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        const auto at = position.find(allCorners[3 * f + static_cast<std::size_t>(c)]);
        if (at == position.end()) // the same on every process
        {
          error = "a face of the patch uses a point that no process holds in the patch";
          return false;
        }
        triangles[f][static_cast<std::size_t>(c)] = static_cast<pointdetail::Index>(at->second);
      }
    }
    pointdetail::WindFacesAlike(
      triangles); // (the untangling counts the faces turning against the rest)
    if (solveOverFaces)
    {
      overFaces = pointdetail::ParameterizeOverFaces(wholePoints, triangles, wholeFixed, wholeUV);
    }
    if (untangle)
    {
      untangled =
        pointdetail::UntangleOverMesh(wholeUV, wholePoints, triangles, wholeFixed, bounds);
    }
  }
  else
  {
    untangled = pointdetail::UntangleOverPoints(
      wholeUV, wholePoints, wholeNormals, wholeFixed, neighbors, 0.0, bounds);
  }
  localUV.resize(localKeys.size());
  for (std::size_t i = 0; i < localKeys.size(); ++i)
  {
    localUV[i] = wholeUV[position.at(localKeys[i])];
  }
  return true;
}

// The meshless solve; on a mesh solved over its faces (SolveOverMeshFaces), a meshless solve
// that fails (its rings not joined to the loop) gives way to the loop's place on the rectangle
// alone, the faces deciding: when they do not make a disk either, the meshless error stands.
pointdetail::MeshlessParameterizationResult SolveMeshless(vtkMeshlessParameterization* self,
  vtkPolyData* input, const pointdetail::Points3& points, const pointdetail::Points3& normals,
  const pointdetail::IndexList& boundary, pointdetail::MeshlessParameterizationOptions options)
{
  const auto progress =
    vtkPointDetailData::MakeProgress(self, 0.0, self->GetComputeFoldOvers() ? 0.6 : 1.0);
  try
  {
    return pointdetail::ParameterizeMeshless(points, normals, boundary, options, progress);
  }
  catch (const pointdetail::Error& e)
  {
    if (!(self->GetSolveOverMeshFaces() && input->GetNumberOfPolys() > 0))
    {
      throw;
    }
    options.BoundaryOnly = true;
    auto result = pointdetail::ParameterizeMeshless(points, normals, boundary, options, progress);
    std::vector<char> fixed(points.size(), 0);
    for (const pointdetail::Index v : boundary)
    {
      fixed[static_cast<std::size_t>(v)] = 1;
    }
    pointdetail::Points2 probe = result.UV;
    if (!pointdetail::ParameterizeOverFaces(
          points, vtkPointDetailData::FaceTriangles(input), fixed, probe)
           .Solved)
    {
      throw;
    }
    return result; // (solved over the faces next)
  }
}

// whether the input's faces were reconstructed through a cloud's points (vtkPointPatchSelection)
bool IsReconstructed(vtkPolyData* input)
{
  vtkDataArray* flag =
    input->GetFieldData()->GetArray(vtkPointDetailArrays::SurfaceReconstructedName());
  return flag && flag->GetNumberOfTuples() > 0 && flag->GetTuple1(0) != 0;
}

// After the meshless solve (serially): on a mesh, the parameters over its own faces
// (SolveOverMeshFaces), then the untangling of what still folds. The loop's points slide along
// the rectangle's sides while untangling, its corners stay.
void SolveOverFacesAndUntangle(vtkMeshlessParameterization* self, vtkPolyData* input,
  const pointdetail::Points3& points, const pointdetail::Points3& normals,
  const pointdetail::IndexList& boundary, pointdetail::MeshlessParameterizationResult& result,
  const std::array<double, 4>& bounds, pointdetail::FaceParameterizationReport& overFaces,
  pointdetail::UntanglingReport& untangled)
{
  std::vector<char> fixed(points.size(), 0);
  for (pointdetail::Index b : boundary)
  {
    fixed[static_cast<std::size_t>(b)] = 2;
  }
  for (pointdetail::Index c : result.Corners)
  {
    fixed[static_cast<std::size_t>(boundary[static_cast<std::size_t>(c)])] = 1;
  }
  if (input->GetNumberOfPolys() == 0 && self->GetSolveOverTriangulation() &&
    !result.SolvedOverTriangulation)
  {
    vtkWarningWithObjectMacro(
      self, << "the parameters stay the meshless solve's, not solved over the solved points' "
               "triangles: "
            << result.TriangulationReport);
  }
  if (input->GetNumberOfPolys() > 0)
  {
    auto faces = vtkPointDetailData::FaceTriangles(input);
    pointdetail::WindFacesAlike(
      faces); // (the untangling counts the faces turning against the rest)
    if (self->GetSolveOverMeshFaces())
    {
      overFaces = pointdetail::ParameterizeOverFaces(points, faces, fixed, result.UV);
      WarnUnsolved(self, overFaces);
    }
    if (self->GetUntangleMeshFaces())
    {
      untangled = pointdetail::UntangleOverMesh(result.UV, points, faces, fixed, bounds);
      if (untangled.After > 0)
      {
        vtkWarningWithObjectMacro(
          self, << untangled.After << " of the mesh's faces stay folded over in UV");
      }
    }
    if (IsReconstructed(input))
    {
      // one-to-one over the reconstructed faces: whether they are the scan's surface shows in
      // the triangles of the parameters
      std::vector<char> onLoop(points.size(), 0);
      for (pointdetail::Index b : boundary)
      {
        onLoop[static_cast<std::size_t>(b)] = 1;
      }
      const pointdetail::FoldOverReport folds =
        pointdetail::CountFoldsAgainstFaces(points, faces, onLoop, result.UV);
      untangled.Triangles = folds.Triangles;
      untangled.After = folds.Flipped;
      if (untangled.After > 0)
      {
        vtkWarningWithObjectMacro(
          self, << untangled.After << " of the " << untangled.Triangles
                << " triangles of the parameters turn against the faces: the surface "
                   "reconstructed through the points is not the scan's there");
      }
    }
  }
  else if (result.SolvedOverTriangulation)
  {
    std::string refused; // (the caller refuses the patch on the count left in `untangled`)
    if (CountTriangulationFolds(result, untangled, refused))
    {
      WarnTriangulationFolds(self, untangled);
    }
  }
  else if (self->GetUntanglePointCloud())
  {
    untangled = pointdetail::UntangleOverPoints(
      result.UV, points, normals, fixed, self->GetNumberOfNeighbors(), 0.0, bounds);
    if (untangled.After > 0)
    {
      vtkWarningWithObjectMacro(self,
        << untangled.After << " triangles of the parameters stay folded over against the normals");
    }
  }
}

// The loop: the points with a BoundaryIndex, as (index, point) in the order of that index;
// false with the message when there is no such array or two points share an index.
bool ReadLoop(
  vtkPolyData* input, std::vector<std::pair<double, pointdetail::Index>>& loop, std::string& error)
{
  vtkDataArray* boundaryIndex =
    input->GetPointData()->GetArray(vtkPointDetailArrays::BoundaryIndexName());
  if (!boundaryIndex || boundaryIndex->GetNumberOfComponents() != 1)
  {
    error = std::string("the input has no point array \"") +
      vtkPointDetailArrays::BoundaryIndexName() +
      "\" (the ordered boundary loop); select the patch with vtkPointPatchSelection";
    return false;
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    const double position = boundaryIndex->GetComponent(i, 0);
    if (position >= 0)
    {
      loop.emplace_back(position, i);
    }
  }
  std::sort(loop.begin(), loop.end());
  for (std::size_t k = 1; k < loop.size(); ++k)
  {
    if (loop[k].first == loop[k - 1].first)
    {
      std::ostringstream message;
      message << "two points have the same " << vtkPointDetailArrays::BoundaryIndexName() << " "
              << loop[k].first << ": the boundary loop is not a simple ordered loop";
      error = message.str();
      return false;
    }
  }
  return true;
}

// The points' numbers as in the cloud (OriginalIds): the same choices as when the patch is split
// over processes; none when the ids are no numbering (resampled samples are -1, appended pieces
// repeat)
std::vector<std::int64_t> PointNumbering(vtkPolyData* input)
{
  std::vector<std::int64_t> keys;
  if (vtkDataArray* ids = input->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName()))
  {
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      keys.push_back(static_cast<std::int64_t>(ids->GetTuple1(i)));
    }
    std::vector<std::int64_t> sorted = keys;
    std::sort(sorted.begin(), sorted.end());
    if ((!sorted.empty() && sorted.front() < 0) ||
      std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
      keys.clear();
    }
  }
  return keys;
}

// One process's piece of a patch split over processes, as the core takes it: all its points'
// keys, which are copies of points other processes own, its own points (coincident ones too:
// the core merges them as serially) and its own loop points with their BoundaryIndex.
struct DistributedPiece
{
  std::vector<char> Copied;
  std::vector<std::int64_t> Keys;
  std::vector<std::pair<pointdetail::Index, double>> LoopHere;
  std::vector<pointdetail::Index> OwnIndex; // of each point among the own ones, -1 for a copy
  pointdetail::Points3 OwnPoints, OwnNormals;
  std::vector<std::int64_t> OwnKeys;
};

bool ReadDistributedPiece(vtkPolyData* input, DistributedPiece& piece, std::string& error)
{
  using namespace vtkPointDetailData;
  const vtkIdType n = input->GetNumberOfPoints();
  piece.Copied = vtkPointDetailParallel::CopiedPoints(input);
  if (n == 0)
  {
    return true;
  }
  pointdetail::Points3 points, normals;
  vtkDataArray* ids = input->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName());
  ids = ids ? ids : input->GetPointData()->GetGlobalIds();
  vtkDataArray* boundaryIndex =
    input->GetPointData()->GetArray(vtkPointDetailArrays::BoundaryIndexName());
  if (!ReadPoints(input, points, error) || !ReadNormals(input, normals, error))
  {
    return false;
  }
  if (normals.empty())
  {
    error = "a patch split over processes needs its normals (vtkPointPatchSelection gives them)";
    return false;
  }
  if (!ids || !boundaryIndex)
  {
    error = std::string("a patch split over processes needs the point arrays \"") +
      vtkPointDetailArrays::OriginalIdsName() + "\" (or global ids) and \"" +
      vtkPointDetailArrays::BoundaryIndexName() + "\" (select it with vtkPointPatchSelection)";
    return false;
  }
  piece.OwnIndex.assign(static_cast<std::size_t>(n), -1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    piece.Keys.push_back(static_cast<std::int64_t>(ids->GetTuple1(i)));
    if (piece.Keys.back() < 0)
    {
      error = std::string("a patch split over processes needs distinct, non-negative \"") +
        vtkPointDetailArrays::OriginalIdsName() +
        "\" (resampled samples have -1): select the patch again";
      return false;
    }
    if (piece.Copied[static_cast<std::size_t>(i)])
    {
      continue; // (a copy's owner has it)
    }
    piece.OwnIndex[static_cast<std::size_t>(i)] =
      static_cast<pointdetail::Index>(piece.OwnPoints.size());
    piece.OwnPoints.push_back(points[static_cast<std::size_t>(i)]);
    piece.OwnNormals.push_back(normals[static_cast<std::size_t>(i)]);
    piece.OwnKeys.push_back(piece.Keys.back());
    const double position = boundaryIndex->GetComponent(i, 0);
    if (position >= 0)
    {
      piece.LoopHere.emplace_back(i, position);
    }
  }
  return true;
}

// Whether a number is held by two points (not as a copy), on every process alike: the points
// are matched across processes by number, and two would be merged.
bool RepeatedNumber(const vtkPointDetailParallel::ControllerGroup& group,
  const DistributedPiece& piece, std::int64_t& number)
{
  std::vector<std::int64_t> keys = group.Gather(piece.OwnKeys);
  std::sort(keys.begin(), keys.end());
  const auto twice = std::adjacent_find(keys.begin(), keys.end());
  number = twice == keys.end() ? 0 : *twice;
  return twice != keys.end();
}

// The result for every point of the piece: its own points' from `result`, the copies' from
// their owners (parameters and subset flags); false on every process when one misses an owner.
bool ShareWithCopies(const vtkPointDetailParallel::ControllerGroup& group,
  vtkMultiProcessController* controller, const DistributedPiece& piece,
  const pointdetail::MeshlessParameterizationResult& result,
  pointdetail::MeshlessParameterizationResult& all, std::string& error)
{
  const std::size_t n = piece.Copied.size();
  std::vector<std::int64_t> wanted;
  std::vector<double> ownValues;
  for (std::size_t k = 0; k < piece.OwnKeys.size(); ++k)
  {
    ownValues.insert(
      ownValues.end(), { result.UV[k].x(), result.UV[k].y(), double(result.Simplified[k]) });
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (piece.Copied[i])
    {
      wanted.push_back(piece.Keys[i]);
    }
  }
  all = result;
  all.UV.assign(n, pointdetail::Vector2::Zero());
  all.Simplified.assign(n, 0);
  bool filled = true; // (a process missing an owner must not leave the others waiting)
  try
  {
    const std::vector<double> given =
      pointdetail::ValuesAtKeys(group, piece.OwnKeys, ownValues, 3, wanted);
    for (std::size_t i = 0, c = 0; i < n; ++i)
    {
      if (!piece.Copied[i])
      {
        all.UV[i] = result.UV[static_cast<std::size_t>(piece.OwnIndex[i])];
        all.Simplified[i] = result.Simplified[static_cast<std::size_t>(piece.OwnIndex[i])];
        continue;
      }
      all.UV[i] = pointdetail::Vector2(given[3 * c], given[3 * c + 1]);
      all.Simplified[i] = static_cast<char>(given[3 * c + 2]);
      ++c;
    }
  }
  catch (const std::exception& e)
  {
    filled = false;
    error = e.what();
  }
  if (!vtkPointDetailParallel::AllAgree(controller, filled))
  {
    error = filled ? std::string("another process holds a copy of a point no process owns") : error;
    return false;
  }
  return true;
}

// The untangling of the patch split over processes (over all of this process's own points: the
// loop's points slide along the rectangle's sides, its corners stay); false with the message.
bool UntangleSplitPatch(vtkMeshlessParameterization* self,
  const vtkPointDetailParallel::ControllerGroup& group, vtkPolyData* input,
  const DistributedPiece& piece, const std::array<double, 4>& cornerValue, bool faces,
  const std::array<double, 4>& bounds, pointdetail::Points2& uv,
  pointdetail::FaceParameterizationReport& overFaces, pointdetail::UntanglingReport& untangled,
  std::string& error)
{
  std::vector<char> onLoop(piece.Copied.size(), 0);
  for (const auto& [point, value] : piece.LoopHere)
  {
    const bool corner =
      std::find(cornerValue.begin(), cornerValue.end(), value) != cornerValue.end();
    onLoop[static_cast<std::size_t>(point)] = corner ? 1 : 2;
  }
  pointdetail::Points2 ownedUV;
  std::vector<char> ownedFixed;
  for (std::size_t i = 0; i < piece.Copied.size(); ++i)
  {
    if (!piece.Copied[i])
    {
      ownedUV.push_back(uv[i]);
      ownedFixed.push_back(onLoop[i]);
    }
  }
  const bool overMeshFaces = faces && self->GetSolveOverMeshFaces();
  try // (on the gathered patch: alike on every process, an error too)
  {
    return UntangleDistributed(group, input, self->GetNumberOfNeighbors(), piece.OwnKeys,
             piece.OwnPoints, piece.OwnNormals, ownedUV, ownedFixed, faces, bounds, piece.Keys, uv,
             overMeshFaces, faces ? self->GetUntangleMeshFaces() : self->GetUntanglePointCloud(),
             overFaces, untangled, error) &&
      !FoldedOverItself(untangled, faces, error);
  }
  catch (const std::exception& e)
  {
    error = e.what();
    return false;
  }
}

// the loop's positions: its BoundaryIndex values in order, over all processes
std::vector<double> LoopValues(
  const vtkPointDetailParallel::ControllerGroup& group, const DistributedPiece& piece)
{
  std::vector<double> valuesHere;
  for (const auto& entry : piece.LoopHere)
  {
    valuesHere.push_back(entry.second);
  }
  std::vector<double> values = group.Gather(valuesHere);
  std::sort(values.begin(), values.end());
  return values;
}

// the position of a BoundaryIndex value among the loop's values, in order
pointdetail::Index LoopPosition(const std::vector<double>& loopValues, double value)
{
  return static_cast<pointdetail::Index>(
    std::lower_bound(loopValues.begin(), loopValues.end(), value) - loopValues.begin());
}

// this process's loop points (its own index) with their positions in the whole loop
std::vector<std::pair<pointdetail::Index, pointdetail::Index>> LoopPositionsHere(
  const DistributedPiece& piece, const std::vector<double>& loopValues)
{
  std::vector<std::pair<pointdetail::Index, pointdetail::Index>> boundary;
  for (const auto& [point, value] : piece.LoopHere)
  {
    boundary.emplace_back(
      piece.OwnIndex[static_cast<std::size_t>(point)], LoopPosition(loopValues, value));
  }
  return boundary;
}

// whether the patch split over `group` has faces (its own, or those across processes)
bool AnyFaces(const vtkPointDetailParallel::ControllerGroup& group, vtkPolyData* input)
{
  vtkDataArray* across = input->GetFieldData()->GetArray(vtkPointDetailArrays::FaceCornerIdsName());
  const bool here = input->GetNumberOfPolys() > 0 || (across && across->GetNumberOfTuples() > 0);
  return group.Sum(here ? 1.0 : 0.0) > 0.0;
}

// The core's options from the filter's settings, given corners as positions in the whole loop
// (its BoundaryIndex values, in order); false with the message when one is no point of it.
bool SplitPatchOptions(vtkMeshlessParameterization* self, const std::vector<double>& loopValues,
  pointdetail::MeshlessParameterizationOptions& options, std::string& error)
{
  options.NumberOfNeighbors = self->GetNumberOfNeighbors();
  options.SimplifiedPointCount = self->GetSimplifiedPointCount();
  options.SolveOverTriangulation = self->GetSolveOverTriangulation();
  const double* bounds = self->GetParameterBounds();
  std::copy(bounds, bounds + 4, options.Bounds.begin());
  const int* corners = self->GetCorners();
  if (std::none_of(corners, corners + 4, [](int c) { return c >= 0; }))
  {
    return true;
  }
  for (int k = 0; k < 4; ++k)
  {
    const pointdetail::Index at = LoopPosition(loopValues, corners[k]);
    if (at >= static_cast<pointdetail::Index>(loopValues.size()) ||
      loopValues[static_cast<std::size_t>(at)] != corners[k])
    {
      error = "corner " + std::to_string(k) + " (BoundaryIndex " + std::to_string(corners[k]) +
        ") is not a point of the boundary loop";
      return false;
    }
    options.Corners[k] = at;
  }
  return true;
}

// the corners' point ids where they are here, -1 elsewhere
std::array<vtkIdType, 4> CornersHere(
  const DistributedPiece& piece, const std::array<double, 4>& cornerValue)
{
  std::array<vtkIdType, 4> cornerIds{ -1, -1, -1, -1 };
  for (int k = 0; k < 4; ++k)
  {
    for (const auto& [point, v] : piece.LoopHere)
    {
      cornerIds[k] = v == cornerValue[static_cast<std::size_t>(k)] ? point : cornerIds[k];
    }
  }
  return cornerIds;
}

// field data CornerBoundaryIndex: the corners' BoundaryIndex, on every process
void WriteCornerValues(vtkPolyData* output, const std::array<double, 4>& cornerValue)
{
  vtkNew<vtkDoubleArray> cornerValues;
  cornerValues->SetName("CornerBoundaryIndex");
  for (const double value : cornerValue)
  {
    cornerValues->InsertNextValue(value);
  }
  output->GetFieldData()->AddArray(cornerValues);
}

} // namespace

int vtkMeshlessParameterization::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkMeshlessParameterization::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (vtkPointDetailParallel::IsDistributed(this->Controller))
  {
    return this->ParameterizeDistributed(input, output);
  }

  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::Points3 points, normals;
  if (!ReadPoints(input, points, error) || !ReadNormals(input, normals, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  std::vector<std::pair<double, pointdetail::Index>> loop;
  if (!ReadLoop(input, loop, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  pointdetail::IndexList boundary;
  for (const auto& entry : loop)
  {
    boundary.push_back(entry.second);
  }

  pointdetail::MeshlessParameterizationOptions options;
  options.NumberOfNeighbors = this->NumberOfNeighbors;
  options.SimplifiedPointCount = this->SimplifiedPointCount;
  // (a mesh solved over its own faces needs no triangles of its points)
  options.SolveOverTriangulation =
    this->SolveOverTriangulation && !(input->GetNumberOfPolys() > 0 && this->SolveOverMeshFaces);
  std::copy(this->ParameterBounds, this->ParameterBounds + 4, options.Bounds.begin());
  options.PointKeys = PointNumbering(input);
  if (std::any_of(this->Corners, this->Corners + 4, [](int c) { return c >= 0; }))
  {
    for (int k = 0; k < 4; ++k)
    {
      // BoundaryIndex value -> position in the loop
      const auto it =
        std::find_if(loop.begin(), loop.end(), [&](const std::pair<double, pointdetail::Index>& e) {
          return e.first == this->Corners[k];
        });
      if (it == loop.end())
      {
        vtkErrorMacro(<< "corner " << k << " (BoundaryIndex " << this->Corners[k]
                      << ") is not a point of the boundary loop");
        return 0;
      }
      options.Corners[k] = it - loop.begin();
    }
  }

  pointdetail::MeshlessParameterizationResult result;
  pointdetail::FoldOverReport folds;
  pointdetail::FaceParameterizationReport overFaces;
  pointdetail::UntanglingReport untangled;
  bool folded = false;
  const bool computed = CallCore(this, [&] {
    if (normals.empty())
    {
      // the loop's orientation needs normals; estimate them as the selection would
      const pointdetail::NeighborGraph graph =
        pointdetail::NeighborGraph::KNearest(points, this->NumberOfNeighbors);
      normals = pointdetail::EstimateNormals(points, this->NumberOfNeighbors, graph);
    }
    result = SolveMeshless(this, input, points, normals, boundary, options);
    SolveOverFacesAndUntangle(
      this, input, points, normals, boundary, result, options.Bounds, overFaces, untangled);
    folded =
      FoldedOverItself(untangled, input->GetNumberOfPolys() > 0 && !IsReconstructed(input), error);
    if (!folded && this->ComputeFoldOvers)
    {
      folds = pointdetail::CountFoldOvers(points, normals, result.UV);
    }
  });
  if (!computed)
  {
    return 0;
  }
  if (folded)
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  std::array<vtkIdType, 4> cornerIds;
  for (int k = 0; k < 4; ++k)
  {
    cornerIds[k] = boundary[result.Corners[k]];
  }
  WriteParameterization(input, output, result, cornerIds);
  vtkFieldData* fd = output->GetFieldData();
  WriteFoldedCounts(output, untangled);
  if (input->GetNumberOfPolys() > 0 && this->SolveOverMeshFaces)
  {
    WriteFaceSolve(output, overFaces);
  }
  else if (this->SolveOverTriangulation)
  {
    WriteTriangulationSolve(output, result);
  }
  if (this->ComputeFoldOvers)
  {
    vtkNew<vtkIdTypeArray> count;
    count->SetName(vtkPointDetailArrays::FoldOverCountName());
    count->InsertNextValue(folds.Flipped);
    fd->AddArray(count);
    vtkNew<vtkIdTypeArray> triangles;
    triangles->SetName(vtkPointDetailArrays::FoldOverTrianglesName());
    triangles->InsertNextValue(folds.Triangles);
    fd->AddArray(triangles);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMeshlessParameterization::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "SimplifiedPointCount: " << this->SimplifiedPointCount << "\n";
  os << indent << "ParameterBounds: " << this->ParameterBounds[0] << " " << this->ParameterBounds[1]
     << " " << this->ParameterBounds[2] << " " << this->ParameterBounds[3] << "\n";
  os << indent << "Corners: " << this->Corners[0] << " " << this->Corners[1] << " "
     << this->Corners[2] << " " << this->Corners[3] << "\n";
  os << indent << "ComputeFoldOvers: " << this->ComputeFoldOvers << "\n";
  os << indent << "SolveOverMeshFaces: " << this->SolveOverMeshFaces << "\n";
  os << indent << "SolveOverTriangulation: " << this->SolveOverTriangulation << "\n";
  os << indent << "UntangleMeshFaces: " << this->UntangleMeshFaces << "\n";
  os << indent << "UntanglePointCloud: " << this->UntanglePointCloud << "\n";
}

int vtkMeshlessParameterization::ParameterizeDistributed(vtkPolyData* input, vtkPolyData* output)
{
  using namespace vtkPointDetailData;
  vtkMultiProcessController* controller = this->Controller;
  std::string error;
  DistributedPiece piece;
  const bool ok = ReadDistributedPiece(input, piece, error);
  if (!vtkPointDetailParallel::AllAgree(controller, ok))
  {
    vtkErrorMacro(<< (ok ? std::string("another process could not read its piece of the patch")
                         : error));
    return 0;
  }
  const vtkPointDetailParallel::ControllerGroup group(controller);
  std::int64_t twice = 0;
  if (RepeatedNumber(group, piece, twice))
  {
    vtkErrorMacro(<< "two points have the same " << vtkPointDetailArrays::OriginalIdsName()
                  << " (or global id) " << twice
                  << ": a patch split over processes needs distinct numbers");
    return 0;
  }
  const std::vector<double> loopValues = LoopValues(group, piece);
  if (std::adjacent_find(loopValues.begin(), loopValues.end()) != loopValues.end())
  {
    vtkErrorMacro(<< "two points have the same " << vtkPointDetailArrays::BoundaryIndexName()
                  << ": the boundary loop is not a simple ordered loop");
    return 0;
  }
  const auto boundary = LoopPositionsHere(piece, loopValues);
  pointdetail::MeshlessParameterizationOptions options;
  if (!SplitPatchOptions(this, loopValues, options, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  pointdetail::MeshlessParameterizationResult result;
  const bool faces = AnyFaces(group, input);
  options.SolveOverTriangulation =
    options.SolveOverTriangulation && !(faces && this->SolveOverMeshFaces);
  std::string meshlessError; // a meshless solve that failed on a mesh, whose faces may stand in
  const auto solve = [&] {
    // the same on every process until the embedding; an error is everyone's
    result = pointdetail::ParameterizeMeshless(piece.OwnPoints, piece.OwnNormals, piece.OwnKeys,
      boundary, static_cast<pointdetail::Index>(loopValues.size()), options, group,
      MakeProgress(this, 0.0, 1.0));
  };
  const bool solved = CallCore(this, [&] {
    try
    {
      solve();
    }
    catch (const pointdetail::Error& e)
    {
      if (!(faces && this->SolveOverMeshFaces))
      {
        throw;
      }
      meshlessError = e.what(); // (as serially: the faces decide)
      options.BoundaryOnly = true;
      solve();
    }
  });
  if (!solved)
  {
    return 0;
  }
  std::array<double, 4> cornerValue;
  std::transform(result.Corners.begin(), result.Corners.end(), cornerValue.begin(),
    [&](pointdetail::Index c) { return loopValues[static_cast<std::size_t>(c)]; });
  pointdetail::MeshlessParameterizationResult all;
  if (!ShareWithCopies(group, controller, piece, result, all, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  pointdetail::UntanglingReport untangled;
  pointdetail::FaceParameterizationReport overFaces;
  const bool overMeshFaces = faces && this->SolveOverMeshFaces;
  bool done = true;
  if (!faces && result.SolvedOverTriangulation)
  {
    done = CountTriangulationFolds(result, untangled, error); // (alike on every process)
    if (done)
    {
      WarnTriangulationFolds(this, untangled);
    }
  }
  else if (faces ? (this->UntangleMeshFaces || overMeshFaces) : this->UntanglePointCloud != 0)
  {
    done = UntangleSplitPatch(this, group, input, piece, cornerValue, faces, options.Bounds, all.UV,
      overFaces, untangled, error);
  }
  if (!done || (!meshlessError.empty() && !overFaces.Solved))
  {
    vtkErrorMacro(<< (done ? meshlessError : error));
    return 0;
  }
  if (controller->GetLocalProcessId() == 0 && this->ComputeFoldOvers)
  {
    vtkWarningMacro(<< "split over processes, the parameterization does not count fold-overs");
  }
  WriteParameterization(input, output, all, CornersHere(piece, cornerValue));
  WriteCornerValues(output, cornerValue);
  WriteFoldedCounts(output, untangled);
  if (!faces && this->SolveOverTriangulation)
  {
    WriteTriangulationSolve(output, result);
  }
  if (overMeshFaces)
  {
    WriteFaceSolve(output, overFaces);
    if (controller->GetLocalProcessId() == 0)
    {
      WarnUnsolved(this, overFaces);
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}
