// The subcommands that run one stage of the detail pipeline on files.
#include "CommandLineArguments.h"
#include "CommandSupport.h"
#include "Commands.h"
#include "StageReporter.h"

#include "vtkGeometricDetailBlend.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkGeometricDetailMix.h"
#include "vtkGeometricDetailTransfer.h"
#include "vtkMeshlessParameterization.h"
#include "vtkMultilevelBSplineSurface.h"
#include "vtkPointDetailArrays.h"
#include "vtkPointPatchSelection.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <iostream>

namespace pointdetail::cli
{

namespace
{
// --disk CU,CV,A,F or --effective / --filter rectangles, on a filter with a blending belt
template <typename Filter>
void SetBeltRegions(const CommandLineArguments& args, Filter* filter)
{
  if (args.Has("disk"))
  {
    const auto d = args.Numbers("disk", 4);
    filter->SetRegionShapeToDisk();
    filter->SetCenter(d[0], d[1]);
    filter->SetEffectiveRadius(d[2]);
    filter->SetFilterRadius(d[3]);
    return;
  }
  if (args.Has("effective"))
  {
    const auto e = args.Numbers("effective", 4);
    filter->SetEffectiveRegion(e[0], e[1], e[2], e[3]);
  }
  if (args.Has("filter"))
  {
    const auto f = args.Numbers("filter", 4);
    filter->SetFilterRegion(f[0], f[1], f[2], f[3]);
  }
}
} // namespace

int RunSelect(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "input", "output", "seed", "radius", "neighbors", "selection-array" },
    { "quiet", "no-widen", "polar-loop", "rim-only" });
  const auto input = ReadInput(args.Required("input"));
  const std::string output = args.Required("output");
  vtkNew<vtkPointPatchSelection> selection;
  selection->SetInputData(input);
  selection->SetWidenNeighborhood(!args.Has("no-widen"));
  selection->SetReconstructBoundary(!args.Has("polar-loop"));
  selection->SetReconstructSurface(!args.Has("rim-only"));
  if (args.Has("selection-array"))
  {
    selection->SetSelectionArrayName(args.String("selection-array").c_str());
  }
  else
  {
    const auto seed = args.Numbers("seed", 3);
    selection->SetSeedPoint(seed[0], seed[1], seed[2]);
    selection->SetRadius(args.Number("radius", 0.0));
    if (!args.Has("radius"))
    {
      throw UsageError("--radius is required (or --selection-array)");
    }
  }
  selection->SetNumberOfNeighbors(args.Integer("neighbors", selection->GetNumberOfNeighbors()));
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "select", selection, input);
  WriteOutput(selection->GetOutput(), output);
  auto flag = [&](const char* name) {
    vtkDataArray* array = selection->GetOutput()->GetFieldData()->GetArray(name);
    return array && array->GetTuple1(0) > 0;
  };
  std::cerr << "patch of " << selection->GetOutput()->GetNumberOfPoints() << " points written to "
            << output
            << (flag(vtkPointDetailArrays::SurfaceReconstructedName())
                   ? " (following the faces of the surface reconstructed through the points)"
                   : flag("BoundaryReconstructed")
                   ? " (its loop: the boundary of the reconstructed rim)"
                   : "")
            << "\n";
  return 0;
}

int RunParameterize(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "input", "output", "neighbors", "simplified", "bounds", "corners" },
    { "fold-overs", "quiet" });
  const auto input = ReadInput(args.Required("input"));
  const std::string output = args.Required("output");
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputData(input);
  parameterization->SetNumberOfNeighbors(
    args.Integer("neighbors", parameterization->GetNumberOfNeighbors()));
  parameterization->SetSimplifiedPointCount(args.Integer("simplified", 0));
  if (args.Has("bounds"))
  {
    const auto b = args.Numbers("bounds", 4);
    parameterization->SetParameterBounds(b[0], b[1], b[2], b[3]);
  }
  if (args.Has("corners"))
  {
    const auto c = args.Numbers("corners", 4);
    parameterization->SetCorners(static_cast<int>(c[0]), static_cast<int>(c[1]),
      static_cast<int>(c[2]), static_cast<int>(c[3]));
  }
  parameterization->SetComputeFoldOvers(args.Has("fold-overs"));
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "parameterize", parameterization, input);
  WriteOutput(parameterization->GetOutput(), output);
  return 0;
}

int RunFit(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "input", "lattice", "base", "levels", "initial-size" }, { "simplified-subset", "quiet" });
  const auto input = ReadInput(args.Required("input"));
  const std::string lattice = args.Required("lattice");
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(input);
  fit->SetNumberOfLevels(args.Integer("levels", fit->GetNumberOfLevels()));
  if (args.Has("initial-size"))
  {
    const auto size = args.Numbers("initial-size", 0);
    if (size.size() != 1 && size.size() != 2)
    {
      throw UsageError("--initial-size takes one or two numbers of spans");
    }
    fit->SetInitialLatticeSize(static_cast<int>(size[0]), static_cast<int>(size.back()));
  }
  fit->SetFitOnSimplifiedSubset(args.Has("simplified-subset"));
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "fit", fit, input);
  WriteOutput(fit->GetOutput(0), lattice);
  if (args.Has("base"))
  {
    WriteOutput(fit->GetOutput(1), args.String("base"));
  }
  return 0;
}

int RunExtract(const Arguments& arguments)
{
  const CommandLineArguments args(
    arguments, { "input", "lattice", "output", "margin" }, { "no-projection", "quiet" });
  const auto input = ReadInput(args.Required("input"));
  const auto lattice = ReadInput(args.Required("lattice"));
  const std::string output = args.Required("output");
  vtkNew<vtkGeometricDetailExtraction> extraction;
  extraction->SetInputData(input);
  extraction->SetLatticeData(lattice);
  extraction->SetProjectToBaseSurface(!args.Has("no-projection"));
  extraction->SetDomainMargin(args.Number("margin", extraction->GetDomainMargin()));
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "extract", extraction, input);
  WriteOutput(extraction->GetOutput(), output);
  return 0;
}

int RunMap(const Arguments& arguments)
{
  const CommandLineArguments args(
    arguments, { "input", "lattice", "output", "scale" }, { "quiet" });
  const auto input = ReadInput(args.Required("input"));
  const auto lattice = ReadInput(args.Required("lattice"));
  const std::string output = args.Required("output");
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputData(input);
  mapping->SetLatticeData(lattice);
  mapping->SetDetailScale(args.Number("scale", 1.0));
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "map", mapping, input);
  WriteOutput(mapping->GetOutput(), output);
  return 0;
}

int RunBlend(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "target", "source", "lattice", "output", "effective", "filter", "disk" }, { "quiet" });
  const auto target = ReadInput(args.Required("target"));
  const auto source = ReadInput(args.Required("source"));
  const auto lattice = ReadInput(args.Required("lattice"));
  const std::string output = args.Required("output");
  vtkNew<vtkGeometricDetailBlend> blend;
  blend->SetInputData(target);
  blend->SetSourceDetailData(source);
  blend->SetLatticeData(lattice);
  SetBeltRegions(args, blend.GetPointer());
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "blend", blend, target);
  WriteOutput(blend->GetOutput(), output);
  return 0;
}

int RunTransfer(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "source", "target", "output", "lattice", "levels", "scale", "source-features",
      "target-features", "effective", "filter", "disk" },
    { "belt", "quiet" });
  const auto source = ReadInput(args.Required("source"));
  const auto target = ReadInput(args.Required("target"));
  const std::string output = args.Required("output");
  vtkNew<vtkGeometricDetailTransfer> transfer;
  transfer->SetInputData(source);
  transfer->SetTargetData(target);
  transfer->SetNumberOfLevels(args.Integer("levels", transfer->GetNumberOfLevels()));
  transfer->SetDetailScale(args.Number("scale", transfer->GetDetailScale()));
  if (args.Has("source-features") || args.Has("target-features"))
  {
    transfer->SetSourceFeaturesData(ReadInput(args.Required("source-features")));
    transfer->SetTargetFeaturesData(ReadInput(args.Required("target-features")));
  }
  if (args.Has("belt") || args.Has("disk") || args.Has("effective") || args.Has("filter"))
  {
    transfer->UseBeltOn();
    SetBeltRegions(args, transfer.GetPointer());
  }
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "transfer", transfer, source);
  WriteOutput(transfer->GetOutput(0), output);
  if (args.Has("lattice"))
  {
    WriteOutput(transfer->GetOutput(1), args.String("lattice"));
  }
  return 0;
}

int RunMix(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "target", "first", "second", "output", "weight", "levels", "first-scale", "second-scale" },
    { "quiet" });
  const auto target = ReadInput(args.Required("target"));
  const auto first = ReadInput(args.Required("first"));
  const auto second = ReadInput(args.Required("second"));
  const std::string output = args.Required("output");
  vtkNew<vtkGeometricDetailMix> mix;
  mix->SetInputData(target);
  mix->SetFirstSourceData(first);
  mix->SetSecondSourceData(second);
  mix->SetWeight(args.Number("weight", mix->GetWeight()));
  mix->SetNumberOfLevels(args.Integer("levels", mix->GetNumberOfLevels()));
  mix->SetFirstDetailScale(args.Number("first-scale", mix->GetFirstDetailScale()));
  mix->SetSecondDetailScale(args.Number("second-scale", mix->GetSecondDetailScale()));
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "mix", mix, target);
  WriteOutput(mix->GetOutput(0), output);
  return 0;
}

} // namespace pointdetail::cli
