#include "vtkPointDetailData.h"

#include "vtkPointDetailAlgorithm.h"
#include "vtkPointDetailParallel.h"

#include "DetailExtraction.h"
#include "Error.h"
#include "HierarchicalEdit.h"
#include "Parallel.h"
#include "vtkDetailBeltAlgorithm.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <atomic>
#include <cmath>

namespace vtkPointDetailData
{

bool ReadPoints(vtkPointSet* input, pointdetail::Points3& points, std::string& error)
{
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  if (n == 0)
  {
    error = "the input has no points";
    return false;
  }
  points.resize(static_cast<std::size_t>(n));
  vtkPoints* source = input->GetPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    source->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      error = "point " + std::to_string(i) + " has a NaN or infinite coordinate";
      return false;
    }
    points[static_cast<std::size_t>(i)] = pointdetail::Vector3(p[0], p[1], p[2]);
  }
  return true;
}

namespace
{
// the array `name` of `components` components and `count` tuples, else null with a message
vtkDataArray* CheckedArray(
  vtkDataSetAttributes* data, const char* name, vtkIdType count, int components, std::string& error)
{
  vtkDataArray* array = data ? data->GetArray(name) : nullptr;
  if (!array)
  {
    error = std::string("the input has no point array \"") + name + "\"";
    return nullptr;
  }
  if (array->GetNumberOfComponents() != components)
  {
    error = std::string("the point array \"") + name + "\" has " +
      std::to_string(array->GetNumberOfComponents()) + " components, " +
      std::to_string(components) + " expected";
    return nullptr;
  }
  if (array->GetNumberOfTuples() != count)
  {
    error = std::string("the point array \"") + name + "\" has " +
      std::to_string(array->GetNumberOfTuples()) + " values for " + std::to_string(count) +
      " points";
    return nullptr;
  }
  return array;
}

std::string NonFiniteMessage(const char* name, vtkIdType point)
{
  return std::string("the point array \"") + name + "\" has a NaN or infinite value at point " +
    std::to_string(point);
}

template <int Components, typename Vectors>
bool ReadVectorsImpl(vtkDataSetAttributes* data, const char* name, vtkIdType count, Vectors& values,
  std::string& error)
{
  vtkDataArray* array = CheckedArray(data, name, count, Components, error);
  if (!array)
  {
    return false;
  }
  values.resize(static_cast<std::size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
  {
    double t[3] = { 0, 0, 0 };
    array->GetTuple(i, t);
    for (int c = 0; c < Components; ++c)
    {
      if (!std::isfinite(t[c]))
      {
        error = NonFiniteMessage(name, i);
        return false;
      }
      values[static_cast<std::size_t>(i)][c] = t[c];
    }
  }
  return true;
}

template <int N>
bool ViewVectorsImpl(vtkDataSetAttributes* data, const char* name, vtkIdType count,
  pointdetail::VectorView<N>& view, std::vector<Eigen::Matrix<double, N, 1>>& copy,
  std::string& error)
{
  auto* doubles = vtkDoubleArray::SafeDownCast(CheckedArray(data, name, count, N, error));
  if (!doubles)
  {
    if (!error.empty() || !ReadVectorsImpl<N>(data, name, count, copy, error))
    {
      return false;
    }
    view = pointdetail::VectorView<N>(copy);
    return true;
  }
  const double* values = doubles->GetPointer(0);
  const std::size_t n = static_cast<std::size_t>(count) * N;
  // (a sum is finite only if every value is; the loop that finds the culprit runs only then)
  std::atomic<bool> finite{ true };
  pointdetail::ParallelFor(
    0, n,
    [&](std::size_t begin, std::size_t end) {
      double sum = 0.0;
      for (std::size_t k = begin; k < end; ++k)
      {
        sum += values[k] * 0.0;
      }
      if (!std::isfinite(sum))
      {
        finite = false;
      }
    },
    1 << 16);
  if (!finite)
  {
    for (std::size_t k = 0; k < n; ++k)
    {
      if (!std::isfinite(values[k]))
      {
        error = NonFiniteMessage(name, static_cast<vtkIdType>(k / N));
        return false;
      }
    }
  }
  copy.clear();
  view = pointdetail::VectorView<N>(values, static_cast<std::size_t>(count));
  return true;
}

// Fills a typed array straight through its pointer: the generic SetComponent costs a virtual
// call per value, which shows when the mapping writes a million normals per frame.
template <typename ArrayType, typename Vectors>
vtkSmartPointer<vtkDataArray> MakeArrayImpl(const char* name, const Vectors& values, int components)
{
  auto array = vtkSmartPointer<ArrayType>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  auto* out = array->GetPointer(0);
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      out[i * components + c] = static_cast<typename ArrayType::ValueType>(values[i][c]);
    }
  }
  return array;
}
} // namespace

bool ReadVectors(vtkDataSetAttributes* data, const char* name, vtkIdType count,
  pointdetail::Points2& values, std::string& error)
{
  return ReadVectorsImpl<2>(data, name, count, values, error);
}

bool ReadVectors(vtkDataSetAttributes* data, const char* name, vtkIdType count,
  pointdetail::Points3& values, std::string& error)
{
  return ReadVectorsImpl<3>(data, name, count, values, error);
}

bool ViewVectors(vtkDataSetAttributes* data, const char* name, vtkIdType count,
  pointdetail::PointsView2& view, pointdetail::Points2& copy, std::string& error)
{
  return ViewVectorsImpl<2>(data, name, count, view, copy, error);
}

bool ViewVectors(vtkDataSetAttributes* data, const char* name, vtkIdType count,
  pointdetail::PointsView3& view, pointdetail::Points3& copy, std::string& error)
{
  return ViewVectorsImpl<3>(data, name, count, view, copy, error);
}

bool ReadNormals(vtkPointSet* input, pointdetail::Points3& normals, std::string& error)
{
  normals.clear();
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* array = pd->GetNormals();
  if (!array)
  {
    array = pd->GetArray(vtkPointDetailArrays::NormalsName());
  }
  if (!array || array->GetNumberOfComponents() != 3)
  {
    return true;
  }
  if (!ReadVectors(pd, array->GetName() ? array->GetName() : vtkPointDetailArrays::NormalsName(),
        input->GetNumberOfPoints(), normals, error))
  {
    return false;
  }
  for (auto& n : normals)
  {
    const double length = n.norm();
    if (length > 0)
    {
      n /= length;
    }
  }
  return true;
}

vtkSmartPointer<vtkDataArray> MakeArray(const char* name, const pointdetail::Points2& values)
{
  return MakeArrayImpl<vtkDoubleArray>(name, values, 2);
}

vtkSmartPointer<vtkDataArray> MakeArray(const char* name, const pointdetail::Points3& values)
{
  return MakeArrayImpl<vtkDoubleArray>(name, values, 3);
}

vtkSmartPointer<vtkDataArray> MakeFloatArray(const char* name, const pointdetail::Points3& values)
{
  return MakeArrayImpl<vtkFloatArray>(name, values, 3);
}

void WritePoints(vtkPointSet* output, const pointdetail::Points3& points)
{
  output->SetPoints(MakePoints(points));
}

vtkSmartPointer<vtkPoints> MakePoints(const pointdetail::Points3& points)
{
  auto result = vtkSmartPointer<vtkPoints>::New();
  result->SetDataTypeToDouble();
  result->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  auto* data = vtkDoubleArray::SafeDownCast(result->GetData());
  double* raw = data->GetPointer(0);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    raw[3 * i] = points[i].x();
    raw[3 * i + 1] = points[i].y();
    raw[3 * i + 2] = points[i].z();
  }
  return result;
}

bool ReadMask(vtkDataSetAttributes* data, const char* name, vtkIdType count,
  std::vector<char>& mask, std::string& error)
{
  vtkDataArray* array = data && name ? data->GetArray(name) : nullptr;
  if (!array)
  {
    error = std::string("the input has no numeric point array \"") + (name ? name : "") + "\"";
    return false;
  }
  if (array->GetNumberOfTuples() != count)
  {
    error = std::string("the point array \"") + name + "\" has " +
      std::to_string(array->GetNumberOfTuples()) + " values for " + std::to_string(count) +
      " points";
    return false;
  }
  const int components = array->GetNumberOfComponents();
  mask.assign(static_cast<std::size_t>(count), 0);
  for (vtkIdType i = 0; i < count; ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      const double value = array->GetComponent(i, c);
      if (std::isnan(value))
      {
        error =
          std::string("the point array \"") + name + "\" has a NaN at point " + std::to_string(i);
        return false;
      }
      if (value != 0)
      {
        mask[static_cast<std::size_t>(i)] = 1;
      }
    }
  }
  return true;
}

namespace
{
// A point cloud's cells: a vertex of one point per point (as the readers give them), no other
// cells and no cell data, so that the points kept need no look at the cells (a patch of a 20M
// point scan costs the patch)
bool OneVertexAPoint(vtkPolyData* input)
{
  vtkCellArray* verts = input->GetVerts();
  const vtkIdType n = input->GetNumberOfPoints();
  return verts && verts->GetNumberOfCells() == n && verts->GetNumberOfConnectivityIds() == n &&
    input->GetNumberOfLines() == 0 && input->GetNumberOfPolys() == 0 &&
    input->GetNumberOfStrips() == 0 && input->GetCellData()->GetNumberOfArrays() == 0;
}
} // namespace

vtkIdType ExtractPoints(vtkPolyData* input, const pointdetail::IndexList& ids, vtkPolyData* output)
{
  const vtkIdType kept = static_cast<vtkIdType>(ids.size());
  vtkNew<vtkIdList> from;
  from->SetNumberOfIds(kept);
  for (vtkIdType k = 0; k < kept; ++k)
  {
    from->SetId(k, static_cast<vtkIdType>(ids[static_cast<std::size_t>(k)]));
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  input->GetPoints()->GetPoints(from, points);
  output->SetPoints(points);
  output->GetPointData()->CopyAllocate(input->GetPointData(), kept);
  output->GetPointData()->CopyData(input->GetPointData(), from, vtkIdType(0));
  if (OneVertexAPoint(input))
  {
    output->GetCellData()->Initialize();
    output->SetVerts(nullptr);
    output->SetLines(nullptr);
    output->SetPolys(nullptr);
    output->SetStrips(nullptr);
    AddVertexCells(output);
    return kept;
  }
  std::vector<vtkIdType> renumbered(static_cast<std::size_t>(input->GetNumberOfPoints()), -1);
  for (vtkIdType k = 0; k < kept; ++k)
  {
    renumbered[static_cast<std::size_t>(ids[static_cast<std::size_t>(k)])] = k;
  }

  // cell ids run through verts, lines, polys and strips in this order, in both data sets
  output->GetCellData()->CopyAllocate(input->GetCellData());
  vtkIdType inputCell = 0;
  vtkIdType outputCell = 0;
  vtkCellArray* sources[4] = { input->GetVerts(), input->GetLines(), input->GetPolys(),
    input->GetStrips() };
  vtkSmartPointer<vtkCellArray> results[4];
  std::vector<vtkIdType> cell;
  for (int type = 0; type < 4; ++type)
  {
    results[type] = vtkSmartPointer<vtkCellArray>::New();
    vtkCellArray* cells = sources[type];
    if (!cells)
    {
      continue;
    }
    vtkIdType count = 0;
    const vtkIdType* pts = nullptr;
    for (cells->InitTraversal(); cells->GetNextCell(count, pts); ++inputCell)
    {
      cell.resize(static_cast<std::size_t>(count));
      bool inside = count > 0;
      for (vtkIdType j = 0; j < count && inside; ++j)
      {
        cell[static_cast<std::size_t>(j)] = renumbered[static_cast<std::size_t>(pts[j])];
        inside = cell[static_cast<std::size_t>(j)] >= 0;
      }
      if (inside)
      {
        results[type]->InsertNextCell(count, cell.data());
        output->GetCellData()->CopyData(input->GetCellData(), inputCell, outputCell++);
      }
    }
  }
  output->SetVerts(results[0]);
  output->SetLines(results[1]);
  output->SetPolys(results[2]);
  output->SetStrips(results[3]);
  return outputCell;
}

vtkSmartPointer<vtkAbstractArray> AsSourceOriginalIds(vtkAbstractArray* ids)
{
  auto copy = vtkSmartPointer<vtkAbstractArray>::Take(ids->NewInstance());
  copy->DeepCopy(ids);
  copy->SetName(vtkPointDetailArrays::SourceOriginalIdsName());
  return copy;
}

std::vector<std::array<pointdetail::Index, 3>> FaceTriangles(vtkPolyData* data)
{
  std::vector<std::array<pointdetail::Index, 3>> triangles;
  vtkCellArray* polys = data->GetPolys();
  vtkNew<vtkIdList> cell;
  for (polys->InitTraversal(); polys->GetNextCell(cell);)
  {
    for (vtkIdType k = 1; k + 1 < cell->GetNumberOfIds(); ++k)
    {
      triangles.push_back({ cell->GetId(0), cell->GetId(k), cell->GetId(k + 1) });
    }
  }
  return triangles;
}

void AddVertexCells(vtkPolyData* output)
{
  const vtkIdType count = output->GetNumberOfPoints();
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(count, count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  output->SetVerts(verts);
}

void RecordFilePointCount(vtkDataObject* output, vtkIdType count)
{
  if (!output)
  {
    return;
  }
  vtkNew<vtkIdTypeArray> record;
  record->SetName(vtkPointDetailArrays::FilePointCountName());
  record->InsertNextValue(count);
  output->GetFieldData()->AddArray(record);
}

bool ReadLattice(vtkPolyData* input, pointdetail::BSplineLattice& lattice, std::string& error)
{
  vtkFieldData* fd = input ? input->GetFieldData() : nullptr;
  vtkDataArray* dims = fd ? fd->GetArray(vtkPointDetailArrays::LatticeDimensionsName()) : nullptr;
  vtkDataArray* bounds = fd ? fd->GetArray(vtkPointDetailArrays::ParameterBoundsName()) : nullptr;
  if (!dims || !bounds || dims->GetNumberOfValues() != 2 || bounds->GetNumberOfValues() != 4)
  {
    error = "the lattice input is not a base surface lattice: it needs field data "
            "LatticeDimensions (2 values) and ParameterBounds (4 values)";
    return false;
  }
  // stored as one tuple of 2 (4) components or as 2 (4) single values: accept both
  auto valueAt = [](vtkDataArray* array, int k) {
    const int components = array->GetNumberOfComponents();
    return array->GetComponent(k / components, k % components);
  };
  const double nuValue = valueAt(dims, 0);
  const double nvValue = valueAt(dims, 1);
  if (!(nuValue >= 4) || !(nvValue >= 4) || nuValue > 1e6 || nvValue > 1e6)
  {
    error = "the lattice dimensions must be at least 4 x 4 control points (one span)";
    return false;
  }
  const int sizeU = static_cast<int>(nuValue);
  const int sizeV = static_cast<int>(nvValue);
  if (input->GetNumberOfPoints() != static_cast<vtkIdType>(sizeU) * sizeV)
  {
    error = "the lattice has " + std::to_string(input->GetNumberOfPoints()) +
      " control points, but its LatticeDimensions say " + std::to_string(sizeU) + " x " +
      std::to_string(sizeV);
    return false;
  }
  std::array<double, 4> b;
  for (int c = 0; c < 4; ++c)
  {
    b[c] = valueAt(bounds, c);
  }
  if (!std::isfinite(b[0]) || !std::isfinite(b[1]) || !std::isfinite(b[2]) ||
    !std::isfinite(b[3]) || !(b[1] > b[0]) || !(b[3] > b[2]))
  {
    error = "the lattice's ParameterBounds are empty or not finite";
    return false;
  }
  lattice = pointdetail::BSplineLattice(sizeU - 3, sizeV - 3, b);
  pointdetail::Points3 points;
  if (!ReadPoints(input, points, error))
  {
    error = "lattice: " + error;
    return false;
  }
  lattice.Points() = std::move(points);
  return true;
}

void WriteLattice(const pointdetail::BSplineLattice& lattice, vtkPolyData* output)
{
  WritePoints(output, lattice.Points());
  const int nu = lattice.SizeU();
  const int nv = lattice.SizeV();
  vtkNew<vtkCellArray> quads;
  quads->AllocateEstimate((nu - 1) * (nv - 1), 4);
  for (int j = 0; j + 1 < nv; ++j)
  {
    for (int i = 0; i + 1 < nu; ++i)
    {
      const vtkIdType quad[4] = { i + j * nu, i + 1 + j * nu, i + 1 + (j + 1) * nu,
        i + (j + 1) * nu };
      quads->InsertNextCell(4, quad);
    }
  }
  output->SetPolys(quads);

  vtkNew<vtkIntArray> dims;
  dims->SetName(vtkPointDetailArrays::LatticeDimensionsName());
  dims->SetNumberOfComponents(2);
  dims->InsertNextTuple2(nu, nv);
  vtkNew<vtkDoubleArray> bounds;
  bounds->SetName(vtkPointDetailArrays::ParameterBoundsName());
  bounds->SetNumberOfComponents(4);
  const auto& b = lattice.Bounds();
  bounds->InsertNextTuple4(b[0], b[1], b[2], b[3]);
  output->GetFieldData()->AddArray(dims);
  output->GetFieldData()->AddArray(bounds);

  // (i, j) of every control point, so that widgets and scripts can address it
  vtkNew<vtkIntArray> ij;
  ij->SetName("LatticeIndex");
  ij->SetNumberOfComponents(2);
  ij->SetNumberOfTuples(static_cast<vtkIdType>(nu) * nv);
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      ij->SetTypedTuple(i + j * nu, std::array<int, 2>{ i, j }.data());
    }
  }
  output->GetPointData()->AddArray(ij);
}

void UpdateLatticePoints(const pointdetail::BSplineLattice& lattice, vtkPolyData* output)
{
  WritePoints(output, lattice.Points());
}

bool FindHandle(const pointdetail::BSplineLattice& lattice, const double handle[3], double radius,
  pointdetail::Vector2& uv, std::string& error)
{
  const pointdetail::Vector3 p(handle[0], handle[1], handle[2]);
  if (!p.allFinite())
  {
    error = "the handle point is not finite";
    return false;
  }
  if (!(radius > 0.0 && std::isfinite(radius)))
  {
    error = "the radius of the edited region must be positive and finite (it is " +
      std::to_string(radius) + ")";
    return false;
  }
  uv = pointdetail::NearestParameter(lattice, p);
  const double distance = (lattice.Evaluate(uv.x(), uv.y()) - p).norm();
  if (!(distance <= radius))
  {
    error = "the handle is not on the patch: it is " + std::to_string(distance) +
      " from the base surface, more than the radius " + std::to_string(radius);
    return false;
  }
  return true;
}

int EditLevel(const pointdetail::BSplineLattice& lattice, int level, double band)
{
  if (level >= 0)
  {
    return level;
  }
  return band > 0.0 && std::isfinite(band) ? pointdetail::CoarseningForWidth(lattice, band) : 0;
}

void WriteEditedLattice(vtkPolyData* input, const pointdetail::BSplineLattice& edited,
  const pointdetail::Vector2& handle, int level, vtkPolyData* output)
{
  output->ShallowCopy(input);
  UpdateLatticePoints(edited, output);
  vtkNew<vtkDoubleArray> uv;
  uv->SetName("HandleUV");
  uv->SetNumberOfComponents(2);
  uv->InsertNextTuple2(handle.x(), handle.y());
  output->GetFieldData()->AddArray(uv);
  vtkNew<vtkIntArray> used;
  used->SetName(vtkPointDetailArrays::EditLevelName());
  used->InsertNextValue(level);
  output->GetFieldData()->AddArray(used);
}

pointdetail::BlendingFunction MakeBelt(vtkDetailBeltAlgorithm* filter)
{
  if (filter->GetRegionShape() == vtkDetailBeltAlgorithm::Disk)
  {
    const double* c = filter->GetCenter();
    return pointdetail::BlendingFunction::Disk(
      pointdetail::Vector2(c[0], c[1]), filter->GetEffectiveRadius(), filter->GetFilterRadius());
  }
  const double* e = filter->GetEffectiveRegion();
  const double* f = filter->GetFilterRegion();
  return pointdetail::BlendingFunction::Rectangle(
    { e[0], e[1], e[2], e[3] }, { f[0], f[1], f[2], f[3] });
}

pointdetail::ProgressFunction MakeProgress(vtkAlgorithm* algorithm, double begin, double end)
{
  // split over processes a stage is not stopped on one of them alone (the others would wait
  // for it in their next collective step): there the abort is not honoured
  auto* own = vtkPointDetailAlgorithm::SafeDownCast(algorithm);
  const bool stoppable = !own || !vtkPointDetailParallel::IsDistributed(own->GetController());
  return [algorithm, begin, end, stoppable](double fraction) {
    algorithm->UpdateProgress(begin + (end - begin) * fraction);
    if (stoppable && algorithm->GetAbortExecute())
    {
      throw pointdetail::Cancelled();
    }
  };
}

bool CallCore(vtkAlgorithm* algorithm, const std::function<void()>& work)
{
  try
  {
    work();
    return true;
  }
  catch (const pointdetail::Cancelled&)
  {
    algorithm->SetAbortExecute(0); // (honoured: the next update runs)
    return false;
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(algorithm, << e.what());
    return false;
  }
}

} // namespace vtkPointDetailData
