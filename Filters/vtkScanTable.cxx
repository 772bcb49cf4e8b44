#include "vtkScanTable.h"

#include "Parallel.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkTypeTraits.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numeric>

namespace pointdetail::vtk
{

namespace
{
using scan::PointColumn;
using scan::PointTable;
using scan::ValueType;

// The metadata the readers keep, carried as field data so that a writer finds it again.
constexpr const char* MetadataNames[] = { "LASHeader", "LASVariableLengthRecords",
  "LASExtendedVariableLengthRecords", "PCDFields", "PCDViewpoint", "PTXScanHeaders", "E57ScanPoses",
  "E57ScanNames" };

// memcpy of `size` bytes; none (and no pointer looked at) when there are none
void CopyBytes(void* to, const void* from, std::size_t size)
{
  if (size > 0)
  {
    std::memcpy(to, from, size);
  }
}

// `array` takes over `block`, `count` values a LargeBuffer released: no copy (a 20M-point scan's
// gigabyte is not written twice)
template <typename T>
void Adopt(vtkAOSDataArrayTemplate<T>* array, void* block, std::size_t count)
{
  if (count == 0 || !block)
  {
    std::free(block);
    array->SetNumberOfTuples(0);
    return;
  }
  array->SetArray(static_cast<T*>(block), static_cast<vtkIdType>(count), 0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
}

template <typename T>
vtkSmartPointer<vtkDataArray> ArrayOf(PointColumn& column, vtkIdType n)
{
  // the concrete class of the type (a vtkUnsignedCharArray, a vtkFloatArray...), which is what
  // a SafeDownCast of the caller's looks for
  auto array =
    vtkSmartPointer<vtkAOSDataArrayTemplate<T>>::Take(vtkAOSDataArrayTemplate<T>::SafeDownCast(
      vtkDataArray::CreateDataArray(vtkTypeTraits<T>::VTK_TYPE_ID)));
  if (!array)
  {
    array = vtkSmartPointer<vtkAOSDataArrayTemplate<T>>::New();
  }
  array->SetName(column.Name.c_str());
  array->SetNumberOfComponents(column.Components);
  const std::size_t count =
    static_cast<std::size_t>(n) * static_cast<std::size_t>(column.Components);
  if (column.Bytes.size() != count * sizeof(T))
  {
    // (a column short of the table, which no reader makes: what it has, the rest zeros)
    array->SetNumberOfTuples(n);
    array->Fill(0);
    CopyBytes(
      array->GetPointer(0), column.Bytes.data(), std::min(column.Bytes.size(), count * sizeof(T)));
    return array;
  }
  Adopt(array.Get(), column.Bytes.Release(), count);
  return array;
}

vtkSmartPointer<vtkCellArray> VertexCells(vtkIdType n)
{
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const auto fill = [n](auto offsets, auto connectivity) {
    using Index = typename std::remove_pointer_t<decltype(offsets)>::ValueType;
    const std::size_t count = static_cast<std::size_t>(n);
    LargeBuffer<Index> starts(count + 1), indices(count);
    ParallelFor(0, count + 1, [&](std::size_t begin, std::size_t end) {
      std::iota(starts.begin() + begin, starts.begin() + end, static_cast<Index>(begin));
      std::iota(
        indices.begin() + begin, indices.begin() + std::min(end, count), static_cast<Index>(begin));
    });
    Adopt(offsets, starts.Release(), count + 1);
    Adopt(connectivity, indices.Release(), count);
  };
  // 32-bit indices where they reach: half the memory of a vertex cell a point
  if (n < std::numeric_limits<std::int32_t>::max())
  {
    auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
    auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
    fill(offsets.Get(), connectivity.Get());
    cells->SetData(offsets, connectivity);
  }
  else
  {
    auto offsets = vtkSmartPointer<vtkTypeInt64Array>::New();
    auto connectivity = vtkSmartPointer<vtkTypeInt64Array>::New();
    fill(offsets.Get(), connectivity.Get());
    cells->SetData(offsets, connectivity);
  }
  return cells;
}

ValueType ValueTypeOfVtk(int vtkType, bool& known)
{
  known = true;
  switch (vtkType)
  {
    case VTK_SIGNED_CHAR:
    case VTK_CHAR:
      return ValueType::Int8;
    case VTK_UNSIGNED_CHAR:
      return ValueType::UInt8;
    case VTK_SHORT:
      return ValueType::Int16;
    case VTK_UNSIGNED_SHORT:
      return ValueType::UInt16;
    case VTK_INT:
      return ValueType::Int32;
    case VTK_UNSIGNED_INT:
      return ValueType::UInt32;
    case VTK_LONG:
    case VTK_LONG_LONG:
    case VTK_ID_TYPE:
      return ValueType::Int64;
    case VTK_UNSIGNED_LONG:
    case VTK_UNSIGNED_LONG_LONG:
      return ValueType::UInt64;
    case VTK_FLOAT:
      return ValueType::Float32;
    case VTK_DOUBLE:
      return ValueType::Float64;
    default:
      known = false;
      return ValueType::Float64;
  }
}

bool IsColorName(const std::string& name)
{
  return name == "Colors" || name == "RGB" || name == "RGBA" || name == "colors" || name == "Color";
}
} // namespace

vtkSmartPointer<vtkPolyData> PolyDataFromScanTable(PointTable& table)
{
  const vtkIdType n = static_cast<vtkIdType>(table.Size());
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  Adopt(coordinates.Get(), table.Positions.Release(), 3 * static_cast<std::size_t>(n));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);

  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  if (table.FaceOffsets.size() > 1)
  {
    // a mesh's faces (PLY): its polygons, no vertex cells
    auto offsets = vtkSmartPointer<vtkTypeInt64Array>::New();
    auto connectivity = vtkSmartPointer<vtkTypeInt64Array>::New();
    const std::size_t faces = table.FaceOffsets.size(), corners = table.FaceIndices.size();
    Adopt(offsets.Get(), table.FaceOffsets.Release(), faces);
    Adopt(connectivity.Get(), table.FaceIndices.Release(), corners);
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    polys->SetData(offsets, connectivity);
    data->SetPolys(polys);
  }
  else
  {
    data->SetVerts(VertexCells(n));
  }
  for (PointColumn& column : table.Columns)
  {
    vtkSmartPointer<vtkDataArray> array = scan::DispatchValueType(
      column.Type, [&](auto value) { return ArrayOf<decltype(value)>(column, n); });
    data->GetPointData()->AddArray(array);
    if (column.Name == "Colors")
    {
      data->GetPointData()->SetScalars(array);
    }
    else if (column.Name == "Normals" && column.Components == 3)
    {
      data->GetPointData()->SetNormals(array);
    }
    else if (column.Name == "TextureCoordinates" && column.Components == 2)
    {
      data->GetPointData()->SetTCoords(array);
    }
  }
  for (const auto& [name, bytes] : table.Metadata)
  {
    auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
    array->SetName(name.c_str());
    array->SetNumberOfValues(static_cast<vtkIdType>(bytes.size()));
    std::copy(bytes.begin(), bytes.end(), array->GetPointer(0));
    data->GetFieldData()->AddArray(array);
  }
  return data;
}

PointTable ScanTableFromPolyData(vtkPolyData* data)
{
  PointTable table;
  const vtkIdType n = data->GetNumberOfPoints();
  table.Positions.resize(static_cast<std::size_t>(n));
  if (vtkPoints* points = data->GetPoints())
  {
    if (auto* doubles = vtkDoubleArray::SafeDownCast(points->GetData()))
    {
      CopyBytes(table.Positions.data(), doubles->GetPointer(0), sizeof(double) * 3 * table.Size());
    }
    else
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        points->GetPoint(i, table.Positions[static_cast<std::size_t>(i)].data());
      }
    }
  }
  vtkPointData* pointData = data->GetPointData();
  vtkDataArray* normals = pointData->GetNormals();
  vtkDataArray* scalars = pointData->GetScalars();
  for (int a = 0; a < pointData->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pointData->GetArray(a);
    if (!array || !array->GetName() || array->GetNumberOfTuples() != n)
    {
      continue;
    }
    bool known = false;
    const ValueType type = ValueTypeOfVtk(array->GetDataType(), known);
    std::string name = array->GetName();
    if (array == normals && array->GetNumberOfComponents() == 3)
    {
      name = "Normals";
    }
    else if ((array == scalars || IsColorName(name)) && type == ValueType::UInt8 &&
      (array->GetNumberOfComponents() == 3 || array->GetNumberOfComponents() == 4) &&
      !table.Find("Colors"))
    {
      name = "Colors";
    }
    if (!known || table.Find(name))
    {
      continue;
    }
    PointColumn& column = table.AddColumn(name, type, array->GetNumberOfComponents());
    if (vtkDataArray::GetDataTypeSize(array->GetDataType()) ==
        static_cast<int>(scan::ValueSize(type)) &&
      array->HasStandardMemoryLayout())
    {
      CopyBytes(column.Bytes.data(), array->GetVoidPointer(0), column.Bytes.size());
    }
    else
    {
      for (vtkIdType i = 0; i < n; ++i)
        for (int c = 0; c < column.Components; ++c)
          column.SetValue(static_cast<std::size_t>(i), c, array->GetComponent(i, c));
    }
  }
  vtkFieldData* fields = data->GetFieldData();
  for (const char* name : MetadataNames)
  {
    if (auto* bytes =
          vtkUnsignedCharArray::SafeDownCast(fields ? fields->GetAbstractArray(name) : nullptr))
    {
      const std::uint8_t* begin = bytes->GetPointer(0);
      table.Metadata[name].assign(begin, begin + bytes->GetNumberOfValues());
    }
  }
  return table;
}

} // namespace pointdetail::vtk
