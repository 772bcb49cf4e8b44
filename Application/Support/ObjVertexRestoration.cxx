// PointDetail application support: the OBJ file's vertices (see ObjVertexRestoration.h).
#include "ObjVertexRestoration.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <array>
#include <cstddef>
#include <map>

namespace pointdetail::io::detail
{

vtkSmartPointer<vtkPolyData> RestoreObjVertices(
  vtkPolyData* split, const std::vector<double>& vertices)
{
  const vtkIdType numberOfVertices = static_cast<vtkIdType>(vertices.size() / 3);
  // compared in float: the reader stores split points as float
  auto key = [](const double* p) {
    return std::array<float, 3>{ { static_cast<float>(p[0]), static_cast<float>(p[1]),
      static_cast<float>(p[2]) } };
  };
  std::map<std::array<float, 3>, vtkIdType> byPosition;
  for (vtkIdType v = numberOfVertices - 1; v >= 0; --v)
  {
    // backwards, so that coincident vertices map to the first of them
    byPosition[key(vertices.data() + 3 * v)] = v;
  }
  const vtkIdType numberOfPoints = split->GetNumberOfPoints();
  std::vector<vtkIdType> vertexOf(static_cast<std::size_t>(numberOfPoints));
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    split->GetPoint(i, p);
    const auto found = byPosition.find(key(p));
    if (found == byPosition.end())
    {
      return nullptr;
    }
    vertexOf[static_cast<std::size_t>(i)] = found->second;
  }

  auto output = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numberOfVertices);
  for (vtkIdType v = 0; v < numberOfVertices; ++v)
  {
    points->SetPoint(v, vertices.data() + 3 * v);
  }
  output->SetPoints(points);
  auto renumber = [&vertexOf](vtkCellArray* cells) {
    vtkNew<vtkCellArray> result;
    vtkNew<vtkIdList> cell;
    for (vtkIdType c = 0; cells && c < cells->GetNumberOfCells(); ++c)
    {
      cells->GetCellAtId(c, cell);
      for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
      {
        cell->SetId(k, vertexOf[static_cast<std::size_t>(cell->GetId(k))]);
      }
      result->InsertNextCell(cell);
    }
    return result;
  };
  output->SetVerts(renumber(split->GetVerts()));
  output->SetLines(renumber(split->GetLines()));
  output->SetPolys(renumber(split->GetPolys()));
  output->SetStrips(renumber(split->GetStrips()));
  output->GetCellData()->ShallowCopy(split->GetCellData());

  // the point arrays, first point on a vertex wins; vertices no face uses get zeros
  vtkPointData* from = split->GetPointData();
  vtkPointData* to = output->GetPointData();
  to->CopyAllocate(from, numberOfVertices);
  std::vector<bool> taken(static_cast<std::size_t>(numberOfVertices), false);
  for (int a = 0; a < from->GetNumberOfArrays(); ++a)
  {
    if (vtkDataArray* array = to->GetArray(a))
    {
      array->SetNumberOfTuples(numberOfVertices);
      array->Fill(0.0);
    }
  }
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    const vtkIdType v = vertexOf[static_cast<std::size_t>(i)];
    if (!taken[static_cast<std::size_t>(v)])
    {
      taken[static_cast<std::size_t>(v)] = true;
      to->CopyData(from, i, v);
    }
  }
  return output;
}

} // namespace pointdetail::io::detail
