// An edited patch's points written back into its model by their OriginalIds (PatchWriteBack).
#include "PatchWriteBack.h"

#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

namespace
{

vtkSmartPointer<vtkPoints> Line(int n, int type)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataType(type);
  for (int i = 0; i < n; ++i)
  {
    points->InsertNextPoint(i, 0.0, 0.0);
  }
  return points;
}

// the patch of the model's points 2, 5 and 7, moved up by 1, 2 and 3, with ids of `Ids`' type
template <typename Ids>
vtkSmartPointer<vtkPolyData> Patch(int pointType, std::initializer_list<double> ids = { 2, 5, 7 })
{
  auto patch = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataType(pointType);
  vtkNew<Ids> original;
  original->SetName("OriginalIds");
  double up = 1.0;
  for (double id : ids)
  {
    points->InsertNextPoint(id, up, 0.0);
    original->InsertNextTuple1(id);
    up += 1.0;
  }
  patch->SetPoints(points);
  patch->GetPointData()->AddArray(original);
  return patch;
}

void ExpectMoved(vtkPoints* model)
{
  for (vtkIdType i = 0; i < model->GetNumberOfPoints(); ++i)
  {
    double p[3];
    model->GetPoint(i, p);
    const double up = i == 2 ? 1.0 : i == 5 ? 2.0 : i == 7 ? 3.0 : 0.0;
    EXPECT_EQ(p[0], static_cast<double>(i)) << i;
    EXPECT_EQ(p[1], up) << i;
  }
}

} // namespace

TEST(PatchWriteBack, EachPatchPointGoesToItsOriginalIdAndNoOtherMoves)
{
  std::string error;
  auto model = Line(10, VTK_DOUBLE); // the pipeline's own: in place
  ASSERT_TRUE(pointdetail::io::WritePatchBack(Patch<vtkIdTypeArray>(VTK_DOUBLE), model, error))
    << error;
  ExpectMoved(model);
  auto floats = Line(10, VTK_FLOAT); // a model as read, ids of another type
  ASSERT_TRUE(pointdetail::io::WritePatchBack(Patch<vtkIntArray>(VTK_FLOAT), floats, error))
    << error;
  ExpectMoved(floats);
}

TEST(PatchWriteBack, APatchWithoutItsIdsOrWithAnIdOffTheModelIsAnErrorAndChangesNothing)
{
  std::string error;
  auto model = Line(10, VTK_DOUBLE);
  auto noIds = Patch<vtkIdTypeArray>(VTK_DOUBLE);
  noIds->GetPointData()->RemoveArray("OriginalIds");
  EXPECT_FALSE(pointdetail::io::WritePatchBack(noIds, model, error));
  EXPECT_NE(error.find("OriginalIds"), std::string::npos) << error;
  error.clear();
  EXPECT_FALSE(
    pointdetail::io::WritePatchBack(Patch<vtkIdTypeArray>(VTK_DOUBLE, { 2, 5, 10 }), model, error));
  EXPECT_NE(error.find("no point of the model (10 points)"), std::string::npos) << error;
  for (vtkIdType i = 0; i < model->GetNumberOfPoints(); ++i)
  {
    double p[3];
    model->GetPoint(i, p);
    EXPECT_EQ(p[1], 0.0) << i;
  }
}
