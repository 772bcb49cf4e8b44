#include "VtkMessageCapture.h"

#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyDataAlgorithm.h>

#include <gtest/gtest.h>

using pointdetail::io::VtkMessageCapture;

namespace
{
// a source that says what it is told and fails when told to
class vtkTalkingSource : public vtkPolyDataAlgorithm
{
public:
  static vtkTalkingSource* New();
  vtkTypeMacro(vtkTalkingSource, vtkPolyDataAlgorithm);
  bool Warn = false;
  bool Err = false;
  bool Fail = false;

protected:
  vtkTalkingSource() { this->SetNumberOfInputPorts(0); }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override
  {
    if (this->Warn)
    {
      vtkWarningMacro("the input is odd");
    }
    if (this->Err)
    {
      vtkErrorMacro("the input is wrong");
      vtkErrorMacro("and so is the other   ");
    }
    return this->Fail ? 0 : 1;
  }
};
vtkStandardNewMacro(vtkTalkingSource);
} // namespace

TEST(VtkMessageCapture, KeepsErrorsAndWarningsApartWithoutVtksPrefix)
{
  vtkNew<vtkTalkingSource> source;
  source->Warn = source->Err = source->Fail = true;
  const VtkMessageCapture messages(source);
  source->Update();
  EXPECT_EQ(messages.Errors(), "the input is wrong; and so is the other");
  EXPECT_EQ(messages.Warnings(), "the input is odd");
  EXPECT_TRUE(messages.RequestFailed());
  EXPECT_TRUE(messages.Failed(source));
  EXPECT_EQ(messages.Describe("fallback"), messages.Errors());
}

TEST(VtkMessageCapture, WarningsAloneDoNotFailButExplainAFailure)
{
  vtkNew<vtkTalkingSource> source;
  source->Warn = true;
  const VtkMessageCapture messages(source);
  source->Update();
  EXPECT_FALSE(messages.Failed(source));
  EXPECT_EQ(messages.Describe("fallback"), "the input is odd");
  source->Fail = true;
  source->Modified();
  source->Update();
  EXPECT_TRUE(messages.Failed(source)); // the executive's report of the failed request
  EXPECT_EQ(messages.Errors(), "");
}

TEST(VtkMessageCapture, SaysNothingAndStopsListeningWhenItEnds)
{
  vtkNew<vtkTalkingSource> source;
  {
    const VtkMessageCapture messages(source);
    EXPECT_TRUE(source->HasObserver(vtkCommand::ErrorEvent));
    source->Update();
    EXPECT_FALSE(messages.Failed(source));
    EXPECT_EQ(messages.Describe("nothing said"), "nothing said");
  }
  EXPECT_FALSE(source->HasObserver(vtkCommand::ErrorEvent));
  EXPECT_FALSE(source->HasObserver(vtkCommand::WarningEvent));
  EXPECT_FALSE(source->GetExecutive()->HasObserver(vtkCommand::ErrorEvent));
}
