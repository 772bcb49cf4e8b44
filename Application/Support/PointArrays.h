// PointDetail application support: the point arrays the formats write, found by their role
// (normals, colours, texture coordinates), and float copies for VTK's PLY writer.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <vtkFloatArray.h>
#include <vtkSmartPointer.h>

class vtkDataArray;
class vtkPolyData;
class vtkUnsignedCharArray;

namespace pointdetail::io::detail
{

// The point normals: the normals attribute, else an array called "Normals"; nullptr unless it
// has 3 components and a tuple a point. Of any type.
vtkDataArray* FindNormals(vtkPolyData* data);

// An unsigned char RGB or RGBA point array with a tuple a point: the scalars, else one with a
// colour's name ("RGB", "RGBA", "Colors", "Color", "colors").
vtkUnsignedCharArray* FindColors(vtkPolyData* data);

// The texture coordinates attribute, else the pipeline's parameters (the double point array
// "UV", which the filters leave unmarked: VTK's PLY writer takes float texture coordinates
// only), when it has 2 components and a tuple a point; else nullptr. Of any type.
vtkDataArray* FindTextureCoordinates(vtkPolyData* data);

// `array` itself when it is a vtkFloatArray, else a float copy of it under the same name: VTK's
// PLY writer takes normals and texture coordinates for float arrays (and crashes on others).
vtkSmartPointer<vtkFloatArray> AsFloatArray(vtkDataArray* array);

} // namespace pointdetail::io::detail
