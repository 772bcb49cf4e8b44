#include "StageReporter.h"

#include "CommandSupport.h"
#include "VtkMessageCapture.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace pointdetail::cli
{

namespace
{
struct ProgressState
{
  std::string Stage;
  int LastPercent = -1;
};

void ShowProgress(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* state = static_cast<ProgressState*>(clientData);
  const int percent = static_cast<int>(100.0 * static_cast<vtkAlgorithm*>(caller)->GetProgress());
  // a line per 10 % is enough to show that a long stage is alive
  if (percent / 10 != state->LastPercent / 10 || state->LastPercent < 0)
  {
    state->LastPercent = percent;
    std::cerr << "  " << state->Stage << ": " << percent << "%\n";
  }
}
} // namespace

StageReporter::StageReporter(bool quiet)
  : Quiet(quiet)
{
}

void StageReporter::Run(const std::string& stage, vtkAlgorithm* algorithm, long long points)
{
  ProgressState state{ stage };
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(ShowProgress);
  callback->SetClientData(&state);
  unsigned long tag = 0;
  if (!this->Quiet)
  {
    std::cerr << stage << " ...\n";
    tag = algorithm->AddObserver(vtkCommand::ProgressEvent, callback);
  }
  const auto start = std::chrono::steady_clock::now();
  bool ok = false;
  std::string warnings, failure;
  {
    const io::VtkMessageCapture messages(algorithm);
    ok = algorithm->GetExecutive()->Update() != 0 && !messages.Failed(algorithm);
    warnings = messages.Warnings();
    failure = messages.Describe("it said nothing more");
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!this->Quiet)
  {
    algorithm->RemoveObserver(tag);
  }
  if (!ok)
  {
    throw CommandError("the " + stage + " stage failed: " + failure);
  }
  if (!warnings.empty())
  {
    std::cerr << stage << ": warning: " << warnings << "\n";
  }
  this->Record(stage, seconds, points);
}

void StageReporter::Record(const std::string& stage, double seconds, long long points)
{
  this->Rows.push_back({ stage, points, seconds });
}

std::string StageReporter::Table() const
{
  std::ostringstream out;
  std::size_t width = 5;
  for (const auto& row : this->Rows)
  {
    width = std::max(width, row.Stage.size());
  }
  out << std::left << std::setw(static_cast<int>(width)) << "stage"
      << " | " << std::right << std::setw(9) << "points"
      << " | " << std::setw(9) << "seconds"
      << "\n";
  out << std::string(width, '-') << "-+-" << std::string(9, '-') << "-+-" << std::string(9, '-')
      << "\n";
  double total = 0.0;
  for (const auto& row : this->Rows)
  {
    out << std::left << std::setw(static_cast<int>(width)) << row.Stage << " | " << std::right
        << std::setw(9) << (row.Points >= 0 ? std::to_string(row.Points) : std::string("")) << " | "
        << std::setw(9) << std::fixed << std::setprecision(3) << row.Seconds << "\n";
    total += row.Seconds;
  }
  out << std::left << std::setw(static_cast<int>(width)) << "total"
      << " | " << std::setw(9) << ""
      << " | " << std::right << std::setw(9) << std::fixed << std::setprecision(3) << total << "\n";
  return out.str();
}

void RunStage(
  StageReporter& reporter, const std::string& stage, vtkAlgorithm* algorithm, vtkPolyData* input)
{
  reporter.Run(stage, algorithm, input->GetNumberOfPoints());
}

void RunStageAndWrite(const std::string& stage, vtkAlgorithm* algorithm, vtkPolyData* input,
  bool quiet, const std::string& output, const std::string& second)
{
  StageReporter reporter(quiet);
  RunStage(reporter, stage, algorithm, input);
  WriteOutput(vtkPolyData::SafeDownCast(algorithm->GetOutputDataObject(0)), output);
  if (!second.empty())
  {
    WriteOutput(vtkPolyData::SafeDownCast(algorithm->GetOutputDataObject(1)), second);
  }
}

} // namespace pointdetail::cli
