// RecomposeModel, the model after a paste or a transfer: the model's own arrays and field data
// ride on, kept points keep their values, added points take theirs (or the kept points' near
// them: the nearest's class, an interpolated measure).
#include "ModelRecomposition.h"

#include <gtest/gtest.h>

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedShortArray.h>

namespace
{
using pointdetail::io::RecomposeModel;

// points 0..n-1 on the x axis, with an Intensity (10 x), a Classification (2 left of 5, 6 from
// 5 on) and a header in the field data
vtkSmartPointer<vtkPolyData> Row(int n)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkUnsignedShortArray> intensity; // (as a LAS has it: a measure of an integer type)
  intensity->SetName("Intensity");
  vtkNew<vtkUnsignedCharArray> classes;
  classes->SetName("Classification");
  for (int i = 0; i < n; ++i)
  {
    points->InsertNextPoint(i, 0, 0);
    intensity->InsertNextValue(10.0 * i);
    classes->InsertNextValue(i < 5 ? 2 : 6);
  }
  auto model = vtkSmartPointer<vtkPolyData>::New();
  model->SetPoints(points);
  model->GetPointData()->AddArray(intensity);
  model->GetPointData()->AddArray(classes);
  vtkNew<vtkUnsignedCharArray> header;
  header->SetName("LASHeader");
  header->InsertNextValue(42);
  model->GetFieldData()->AddArray(header);
  return model;
}

TEST(ModelRecomposition, TheModelsArraysRideOnAndAddedPointsGetValues)
{
  auto model = Row(10);
  vtkNew<vtkPolyData> added; // two points where 3 and 7 were, dropped, and one between 4 and 5
  vtkNew<vtkPoints> addedPoints;
  addedPoints->InsertNextPoint(3.0, 0.0, 0.0);
  addedPoints->InsertNextPoint(7.25, 0.0, 0.0);
  addedPoints->InsertNextPoint(4.6, 0.0, 0.0);
  added->SetPoints(addedPoints);
  std::vector<char> dropped(10, 0);
  dropped[3] = dropped[7] = 1;
  std::vector<vtkIdType> newIds;
  auto result = RecomposeModel(model, added, dropped, newIds);
  ASSERT_EQ(result->GetNumberOfPoints(), 11);
  auto* intensity =
    vtkUnsignedShortArray::SafeDownCast(result->GetPointData()->GetArray("Intensity"));
  auto* classes =
    vtkUnsignedCharArray::SafeDownCast(result->GetPointData()->GetArray("Classification"));
  ASSERT_NE(intensity, nullptr);
  ASSERT_NE(classes, nullptr);
  for (vtkIdType i = 0; i < 10; ++i)
  {
    if (!dropped[static_cast<std::size_t>(i)])
    {
      EXPECT_EQ(intensity->GetValue(newIds[static_cast<std::size_t>(i)]), 10.0 * i) << i;
      EXPECT_EQ(classes->GetValue(newIds[static_cast<std::size_t>(i)]), i < 5 ? 2 : 6) << i;
    }
  }
  // at 3, between the kept 2 and 4: their mean; at 7.25, nearest the kept 8 (class 6), its
  // intensity from 6 and 8 weighted by inverse distance
  EXPECT_EQ(intensity->GetValue(8), 30);
  const double w6 = 1.0 / 1.25, w8 = 1.0 / 0.75;
  EXPECT_NEAR(intensity->GetValue(9), (60.0 * w6 + 80.0 * w8) / (w6 + w8), 0.5);
  EXPECT_EQ(classes->GetValue(8), 2);
  EXPECT_EQ(classes->GetValue(9), 6);
  // at 4.6, nearest the kept 5: its class (6), not a mean of 2 and 6; its intensity from 4 and 5
  EXPECT_EQ(classes->GetValue(10), 6);
  // (40 / 0.6 + 50 / 0.4) / (1 / 0.6 + 1 / 0.4) = 46 (a hair under, 4.6 being a float): rounded
  EXPECT_EQ(intensity->GetValue(10), 46);
  EXPECT_NE(result->GetFieldData()->GetArray("LASHeader"), nullptr) << "the header was dropped";
}

TEST(ModelRecomposition, AddedPointsKeepTheValuesTheyBring)
{
  auto model = Row(6);
  vtkNew<vtkPolyData> added;
  vtkNew<vtkPoints> addedPoints;
  addedPoints->InsertNextPoint(2.0, 1.0, 0.0);
  added->SetPoints(addedPoints);
  vtkNew<vtkUnsignedShortArray> own;
  own->SetName("Intensity");
  own->InsertNextValue(5000);
  added->GetPointData()->AddArray(own);
  std::vector<vtkIdType> newIds;
  auto result = RecomposeModel(model, added, std::vector<char>(6, 0), newIds);
  auto* intensity = result->GetPointData()->GetArray("Intensity");
  ASSERT_NE(intensity, nullptr);
  EXPECT_EQ(intensity->GetComponent(6, 0), 5000.0);
  // and it is told its id in the result
  auto* ids = vtkIdTypeArray::SafeDownCast(added->GetPointData()->GetArray("OriginalIds"));
  ASSERT_NE(ids, nullptr);
  EXPECT_EQ(ids->GetValue(0), 6);
}

} // namespace
