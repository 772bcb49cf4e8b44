// PointDetail application support: point arrays by role (see PointArrays.h).
#include "PointArrays.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <limits>

namespace pointdetail::io::detail
{
namespace
{

// A double as the nearest float; beyond the float range, an infinity (the plain conversion of
// such a value is undefined behaviour).
float ToFloat(double value)
{
  constexpr double largest = std::numeric_limits<float>::max();
  if (std::isnan(value) || std::abs(value) <= largest)
  {
    return static_cast<float>(value);
  }
  return value > 0 ? std::numeric_limits<float>::infinity()
                   : -std::numeric_limits<float>::infinity();
}

} // namespace

vtkDataArray* FindNormals(vtkPolyData* data)
{
  vtkPointData* pd = data->GetPointData();
  vtkDataArray* normals = pd->GetNormals();
  if (!normals)
  {
    normals = pd->GetArray("Normals");
  }
  if (normals &&
    (normals->GetNumberOfComponents() != 3 ||
      normals->GetNumberOfTuples() != data->GetNumberOfPoints()))
  {
    normals = nullptr;
  }
  return normals;
}

// An unsigned char RGB or RGBA point array: the scalars, else one with a colour's name.
vtkUnsignedCharArray* FindColors(vtkPolyData* data)
{
  vtkPointData* pd = data->GetPointData();
  auto isColor = [data](vtkDataArray* array) {
    auto* colors = vtkUnsignedCharArray::SafeDownCast(array);
    return colors &&
      (colors->GetNumberOfComponents() == 3 || colors->GetNumberOfComponents() == 4) &&
      colors->GetNumberOfTuples() == data->GetNumberOfPoints();
  };
  if (isColor(pd->GetScalars()))
  {
    return vtkUnsignedCharArray::SafeDownCast(pd->GetScalars());
  }
  for (const char* name : { "RGB", "RGBA", "Colors", "Color", "colors" })
  {
    if (isColor(pd->GetArray(name)))
    {
      return vtkUnsignedCharArray::SafeDownCast(pd->GetArray(name));
    }
  }
  return nullptr;
}

vtkDataArray* FindTextureCoordinates(vtkPolyData* data)
{
  vtkDataArray* tcoords = data->GetPointData()->GetTCoords();
  if (!tcoords)
  {
    tcoords = data->GetPointData()->GetArray("UV");
  }
  if (tcoords &&
    (tcoords->GetNumberOfComponents() != 2 ||
      tcoords->GetNumberOfTuples() != data->GetNumberOfPoints()))
  {
    tcoords = nullptr;
  }
  return tcoords;
}

vtkSmartPointer<vtkFloatArray> AsFloatArray(vtkDataArray* array)
{
  if (auto* floats = vtkFloatArray::SafeDownCast(array))
  {
    return floats;
  }
  auto copy = vtkSmartPointer<vtkFloatArray>::New();
  copy->SetName(array->GetName());
  const int components = array->GetNumberOfComponents();
  const vtkIdType tuples = array->GetNumberOfTuples();
  copy->SetNumberOfComponents(components);
  copy->SetNumberOfTuples(tuples);
  for (vtkIdType i = 0; i < tuples; ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      copy->SetTypedComponent(i, c, ToFloat(array->GetComponent(i, c)));
    }
  }
  return copy;
}

} // namespace pointdetail::io::detail
