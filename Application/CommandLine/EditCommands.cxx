// The subcommands that edit a base surface lattice, or paste or resample a detailed patch, on
// files.
#include "CommandLineArguments.h"
#include "CommandSupport.h"
#include "Commands.h"
#include "StageReporter.h"

#include "vtkBaseSurfaceDirectFFD.h"
#include "vtkBaseSurfaceSculpt.h"
#include "vtkBaseSurfaceStretch.h"
#include "vtkBaseSurfaceTwist.h"
#include "vtkDetailResample.h"
#include "vtkPatchPaste.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

namespace pointdetail::cli
{

int RunDirectFFD(const Arguments& arguments)
{
  const CommandLineArguments args(arguments, { "lattice", "constraints", "output" }, { "quiet" });
  const auto lattice = ReadInput(args.Required("lattice"));
  const auto constraints = ReadInput(args.Required("constraints"));
  const std::string output = args.Required("output");
  vtkNew<vtkBaseSurfaceDirectFFD> ffd;
  ffd->SetInputData(lattice);
  ffd->SetConstraintsData(constraints);
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "direct FFD", ffd, lattice);
  WriteOutput(ffd->GetOutput(), output);
  return 0;
}

int RunSculpt(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "lattice", "stroke", "output", "strength", "width", "level", "end-falloff" }, { "quiet" });
  const auto lattice = ReadInput(args.Required("lattice"));
  const auto stroke = ReadInput(args.Required("stroke"));
  const std::string output = args.Required("output");
  vtkNew<vtkBaseSurfaceSculpt> sculpt;
  sculpt->SetInputData(lattice);
  sculpt->SetStrokeData(stroke);
  sculpt->SetStrength(args.Number("strength", sculpt->GetStrength()));
  sculpt->SetWidth(args.Number("width", sculpt->GetWidth()));
  sculpt->SetLevel(args.Integer("level", sculpt->GetLevel()));
  sculpt->SetEndFalloff(args.Number("end-falloff", sculpt->GetEndFalloff()));
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "sculpt", sculpt, lattice);
  WriteOutput(sculpt->GetOutput(), output);
  return 0;
}

int RunTwist(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "lattice", "output", "handle", "angle", "radius", "falloff", "axis", "level" }, { "quiet" });
  const auto lattice = ReadInput(args.Required("lattice"));
  const std::string output = args.Required("output");
  vtkNew<vtkBaseSurfaceTwist> twist;
  twist->SetInputData(lattice);
  const auto handle = args.Numbers("handle", 3);
  twist->SetHandlePoint(handle[0], handle[1], handle[2]);
  twist->SetAngle(args.Number("angle", 0.0));
  twist->SetRadius(args.Number("radius", twist->GetRadius()));
  twist->SetFalloff(args.Number("falloff", twist->GetFalloff()));
  twist->SetLevel(args.Integer("level", twist->GetLevel()));
  if (args.Has("axis"))
  {
    const auto axis = args.Numbers("axis", 3);
    twist->SetAxis(axis[0], axis[1], axis[2]);
  }
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "twist", twist, lattice);
  WriteOutput(twist->GetOutput(), output);
  return 0;
}

int RunStretch(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "lattice", "output", "handle", "move", "path", "radius", "falloff", "level" }, { "quiet" });
  const auto lattice = ReadInput(args.Required("lattice"));
  const std::string output = args.Required("output");
  vtkNew<vtkBaseSurfaceStretch> stretch;
  stretch->SetInputData(lattice);
  const auto handle = args.Numbers("handle", 3);
  stretch->SetHandlePoint(handle[0], handle[1], handle[2]);
  if (args.Has("path"))
  {
    stretch->SetPathData(ReadInput(args.String("path")));
  }
  else
  {
    const auto move = args.Numbers("move", 3);
    stretch->SetMove(move[0], move[1], move[2]);
  }
  stretch->SetRadius(args.Number("radius", stretch->GetRadius()));
  stretch->SetFalloff(args.Number("falloff", stretch->GetFalloff()));
  stretch->SetLevel(args.Integer("level", stretch->GetLevel()));
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "stretch", stretch, lattice);
  WriteOutput(stretch->GetOutput(), output);
  return 0;
}

int RunPaste(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "patch", "host", "lattice", "output", "host-output", "search-radius", "coverage-radius",
      "coverage-gap", "coverage-angle" },
    { "quiet" });
  const auto patch = ReadInput(args.Required("patch"));
  const auto host = ReadInput(args.Required("host"));
  const auto lattice = ReadInput(args.Required("lattice"));
  const std::string output = args.Required("output");
  vtkNew<vtkPatchPaste> paste;
  paste->SetInputData(patch);
  paste->SetHostData(host);
  paste->SetLatticeData(lattice);
  paste->SetSearchRadiusFactor(args.Number("search-radius", paste->GetSearchRadiusFactor()));
  paste->SetCoverageRadius(args.Number("coverage-radius", paste->GetCoverageRadius()));
  paste->SetCoverageGap(args.Number("coverage-gap", paste->GetCoverageGap()));
  paste->SetCoverageAngle(args.Number("coverage-angle", paste->GetCoverageAngle()));
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "paste", paste, patch);
  WriteOutput(paste->GetOutput(0), output);
  if (args.Has("host-output"))
  {
    WriteOutput(paste->GetOutput(1), args.String("host-output"));
  }
  return 0;
}

int RunResample(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "input", "original", "deformed", "output", "insertion-ratio", "thinning-ratio", "passes" },
    { "quiet" });
  const auto input = ReadInput(args.Required("input"));
  const auto original = ReadInput(args.Required("original"));
  const auto deformed = ReadInput(args.Required("deformed"));
  const std::string output = args.Required("output");
  vtkNew<vtkDetailResample> resample;
  resample->SetInputData(input);
  resample->SetOriginalLatticeData(original);
  resample->SetDeformedLatticeData(deformed);
  resample->SetInsertionRatio(args.Number("insertion-ratio", resample->GetInsertionRatio()));
  resample->SetThinningRatio(args.Number("thinning-ratio", resample->GetThinningRatio()));
  resample->SetMaximumPasses(args.Integer("passes", resample->GetMaximumPasses()));
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "resample", resample, input);
  WriteOutput(resample->GetOutput(), output);
  return 0;
}

} // namespace pointdetail::cli
