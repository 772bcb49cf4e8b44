// The subcommands that run one stage of the detail pipeline on files. Each declares its options
// with the stage's own defaults (read from a new filter), then runs the stage on the files.
#include "CommandOptions.h"
#include "CommandSupport.h"
#include "Commands.h"
#include "ModelHelpers.h"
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
#include <memory>

namespace pointdetail::cli
{

namespace
{
// --disk CU,CV,A,F or --effective / --filter rectangles, of a filter with a blending belt
struct BeltOptions
{
  std::vector<double> Effective, Filter, Disk;

  void Declare(CLI::App& command)
  {
    AddNumbers(command, "--effective", this->Effective, "U0,U1,V0,V1",
      "rectangle where the source detail is taken whole", 4);
    AddNumbers(command, "--filter", this->Filter, "U0,U1,V0,V1",
      "rectangle outside which the target is unchanged", 4);
    AddNumbers(command, "--disk", this->Disk, "CU,CV,A,F",
      "disks instead: centre, effective and filter radii", 4)
      ->excludes("--effective")
      ->excludes("--filter");
  }
  bool Given() const
  {
    return !this->Effective.empty() || !this->Filter.empty() || !this->Disk.empty();
  }
  template <typename Filter>
  void Apply(Filter* filter) const
  {
    if (!this->Disk.empty())
    {
      filter->SetRegionShapeToDisk();
      filter->SetCenter(this->Disk[0], this->Disk[1]);
      filter->SetEffectiveRadius(this->Disk[2]);
      filter->SetFilterRadius(this->Disk[3]);
      return;
    }
    if (!this->Effective.empty())
    {
      const auto& e = this->Effective;
      filter->SetEffectiveRegion(e[0], e[1], e[2], e[3]);
    }
    if (!this->Filter.empty())
    {
      const auto& f = this->Filter;
      filter->SetFilterRegion(f[0], f[1], f[2], f[3]);
    }
  }
};

struct SelectOptions
{
  vtkNew<vtkPointPatchSelection> Selection;
  std::string Input, Output, SelectionArray;
  std::vector<double> Seed;
  double Radius = 0.0;
  int Neighbors = Selection->GetNumberOfNeighbors();
  bool NoWiden = false, RimOnly = false, PolarLoop = false, Quiet = false;
};

int Select(SelectOptions& o)
{
  vtkPointPatchSelection* selection = o.Selection;
  if (o.SelectionArray.empty() && (o.Seed.empty() || !(o.Radius > 0.0)))
  {
    throw UsageError("--seed and a positive --radius are required (or --selection-array)");
  }
  const auto input = ReadInput(o.Input);
  selection->SetInputData(input);
  selection->SetWidenNeighborhood(!o.NoWiden);
  selection->SetReconstructBoundary(!o.PolarLoop);
  selection->SetReconstructSurface(!o.RimOnly);
  if (!o.SelectionArray.empty())
  {
    selection->SetSelectionArrayName(o.SelectionArray.c_str());
  }
  else
  {
    selection->SetSeedPoint(o.Seed[0], o.Seed[1], o.Seed[2]);
    selection->SetRadius(o.Radius);
  }
  selection->SetNumberOfNeighbors(o.Neighbors);
  RunStageAndWrite("select", selection, input, o.Quiet, o.Output);
  auto flag = [&](const char* name) {
    vtkDataArray* array = selection->GetOutput()->GetFieldData()->GetArray(name);
    return array && array->GetTuple1(0) > 0;
  };
  std::cerr << "patch of " << selection->GetOutput()->GetNumberOfPoints() << " points written to "
            << o.Output
            << (flag(vtkPointDetailArrays::SurfaceReconstructedName())
                   ? " (following the faces of the surface reconstructed through the points)"
                   : flag(vtkPointDetailArrays::BoundaryReconstructedName())
                   ? " (its loop: the boundary of the reconstructed rim)"
                   : "")
            << "\n";
  return 0;
}
} // namespace

Runner DeclareSelect(CLI::App& command)
{
  auto o = std::make_shared<SelectOptions>();
  AddFile(command, "--input", o->Input, "the model (points, or a mesh)");
  AddDataFile(command, "--output", o->Output, "the patch");
  AddNumbers(command, "--seed", o->Seed, "X,Y,Z", "the model point nearest this is the seed", 3);
  AddNumber(command, "--radius", o->Radius, "geodesic radius of the patch", "R");
  Bounded(
    AddInteger(command, "--neighbors", o->Neighbors, "size of the k-nearest-neighbour graph", "K"),
    3, 100);
  command.add_flag("--no-widen", o->NoWiden,
    "fail rather than try wider neighbourhoods when the rim does not close");
  command.add_flag("--rim-only", o->RimOnly,
    "on a point cloud, select by the rim alone instead of following the faces of a surface "
    "reconstructed through the points");
  command.add_flag("--polar-loop", o->PolarLoop,
    "on a point cloud selected by its rim, order the rim by polar angle instead of taking the "
    "boundary of a surface reconstructed over it");
  command
    .add_option("--selection-array", o->SelectionArray,
      "select the points marked in this point array instead of a geodesic disk")
    ->type_name("NAME")
    ->excludes("--seed");
  AddQuiet(command, o->Quiet);
  return [o] { return Select(*o); };
}

Runner DeclareParameterize(CLI::App& command)
{
  struct Options
  {
    vtkNew<vtkMeshlessParameterization> Parameterization;
    std::string Input, Output;
    int Neighbors = Parameterization->GetNumberOfNeighbors();
    int Simplified = static_cast<int>(Parameterization->GetSimplifiedPointCount());
    std::vector<double> Bounds, Corners;
    bool FoldOvers = false, Quiet = false;
  };
  auto o = std::make_shared<Options>();
  AddFile(command, "--input", o->Input, "the patch (BoundaryIndex from the selection)");
  AddDataFile(command, "--output", o->Output, "the patch with UV");
  Bounded(AddInteger(command, "--neighbors", o->Neighbors, "neighbourhood size", "K"), 3, 64);
  AtLeast(AddInteger(command, "--simplified", o->Simplified,
            "solve only about N points and embed the rest (0: solve all; -1: a fifth of a patch "
            "of 5000 points or more, at most 10000)"),
    -1);
  AddNumbers(command, "--bounds", o->Bounds, "U0,U1,V0,V1", "the rectangle (default 0,1,0,1)", 4);
  AddNumbers(command, "--corners", o->Corners, "A,B,C,D",
    "BoundaryIndex of the rim points on the corners (default: chosen)", 4);
  command.add_flag(
    "--fold-overs", o->FoldOvers, "count the fold-overs into the output's field data");
  AddQuiet(command, o->Quiet);
  return [o] {
    const auto input = ReadInput(o->Input);
    vtkMeshlessParameterization* parameterization = o->Parameterization;
    parameterization->SetInputData(input);
    parameterization->SetNumberOfNeighbors(o->Neighbors);
    parameterization->SetSimplifiedPointCount(o->Simplified);
    if (!o->Bounds.empty())
    {
      const auto& b = o->Bounds;
      parameterization->SetParameterBounds(b[0], b[1], b[2], b[3]);
    }
    if (!o->Corners.empty())
    {
      const auto& c = o->Corners;
      parameterization->SetCorners(static_cast<int>(c[0]), static_cast<int>(c[1]),
        static_cast<int>(c[2]), static_cast<int>(c[3]));
    }
    parameterization->SetComputeFoldOvers(o->FoldOvers);
    RunStageAndWrite("parameterize", parameterization, input, o->Quiet, o->Output);
    return 0;
  };
}

Runner DeclareFit(CLI::App& command)
{
  struct Options
  {
    vtkNew<vtkMultilevelBSplineSurface> Fit;
    std::string Input, Lattice, Base;
    int Levels = Fit->GetNumberOfLevels();
    double Smoothing = Fit->GetSmoothing();
    std::string Method = "automatic";
    std::vector<double> InitialSize;
    bool SimplifiedSubset = false, Quiet = false;
  };
  auto o = std::make_shared<Options>();
  AddFile(command, "--input", o->Input, "the patch with UV");
  AddDataFile(command, "--lattice", o->Lattice, "the base surface's control lattice");
  AddOptionalFile(command, "--base", o->Base, "the base surface at every point");
  Bounded(AddInteger(command, "--levels", o->Levels, "number of levels"), 1, 16);
  command
    .add_option("--method", o->Method,
      "each level: the least-squares fit at its resolution (least-squares; automatic up to a "
      "finest lattice of 16,384 spans) or the paper's local approximation (approximation)")
    ->type_name("M")
    ->check(CLI::IsMember({ "automatic", "least-squares", "approximation" }))
    ->capture_default_str();
  Bounded(AddNumber(command, "--smoothing", o->Smoothing,
            "of least-squares levels: 0 the best approximation at each level, a few hundredths a "
            "low-pass that leaves a feature narrower than a span in the detail whole",
            "S"),
    0, 1e6);
  AddNumbers(command, "--initial-size", o->InitialSize, "M[,N]",
    "spans of the coarsest lattice in u and v (default 2)", 1, 2);
  command.add_flag("--simplified-subset", o->SimplifiedSubset,
    "fit only the points marked in the Simplified array");
  AddQuiet(command, o->Quiet);
  return [o] {
    const auto input = ReadInput(o->Input);
    vtkMultilevelBSplineSurface* fit = o->Fit;
    fit->SetInputData(input);
    fit->SetNumberOfLevels(o->Levels);
    fit->SetSmoothing(o->Smoothing);
    fit->SetFitMethod(o->Method == "least-squares" ? vtkMultilevelBSplineSurface::LEAST_SQUARES
        : o->Method == "approximation"             ? vtkMultilevelBSplineSurface::APPROXIMATION
                                                   : vtkMultilevelBSplineSurface::AUTOMATIC);
    if (!o->InitialSize.empty())
    {
      fit->SetInitialLatticeSize(
        static_cast<int>(o->InitialSize.front()), static_cast<int>(o->InitialSize.back()));
    }
    fit->SetFitOnSimplifiedSubset(o->SimplifiedSubset);
    RunStageAndWrite("fit", fit, input, o->Quiet, o->Lattice, o->Base);
    return 0;
  };
}

Runner DeclareExtract(CLI::App& command)
{
  struct Options
  {
    vtkNew<vtkGeometricDetailExtraction> Extraction;
    std::string Input, Lattice, Output;
    double Margin = Extraction->GetDomainMargin();
    bool NoProjection = false, Quiet = false;
  };
  auto o = std::make_shared<Options>();
  AddFile(command, "--input", o->Input, "the patch with UV");
  AddFile(command, "--lattice", o->Lattice, "its base surface");
  AddDataFile(command, "--output", o->Output, "the patch with Detail (u,v,r,s,t)");
  command.add_flag("--no-projection", o->NoProjection,
    "keep each point's own (u,v) instead of its foot point on the base surface");
  AddNumber(command, "--margin", o->Margin,
    "how far a foot point may leave the domain, in spans of the finest lattice", "SPANS");
  AddQuiet(command, o->Quiet);
  return [o] {
    const auto input = ReadInput(o->Input);
    const auto lattice = ReadInput(o->Lattice);
    vtkGeometricDetailExtraction* extraction = o->Extraction;
    extraction->SetInputData(input);
    extraction->SetLatticeData(lattice);
    extraction->SetProjectToBaseSurface(!o->NoProjection);
    extraction->SetDomainMargin(o->Margin);
    RunStageAndWrite("extract", extraction, input, o->Quiet, o->Output);
    return 0;
  };
}

Runner DeclareMap(CLI::App& command)
{
  struct Options
  {
    std::string Input, Lattice, Output, Model, ModelOutput;
    double Scale = 1.0;
    bool Quiet = false;
  };
  auto o = std::make_shared<Options>();
  AddFile(command, "--input", o->Input, "the patch with UV and Detail");
  AddFile(command, "--lattice", o->Lattice, "the (deformed or other) base surface");
  AddFile(command, "--output", o->Output, "the detailed points on it");
  AddNumber(command, "--scale", o->Scale, "detail scale", "W");
  AddModelWriteBack(command, o->Model, o->ModelOutput);
  AddQuiet(command, o->Quiet);
  return [o] {
    const auto input = ReadInput(o->Input);
    const auto lattice = ReadInput(o->Lattice);
    vtkNew<vtkGeometricDetailMapping> mapping;
    mapping->SetInputData(input);
    mapping->SetLatticeData(lattice);
    mapping->SetDetailScale(o->Scale);
    RunStageAndWrite("map", mapping, input, o->Quiet, o->Output);
    if (!o->Model.empty())
    {
      WriteOutput(ReplacePatch(ReadInput(o->Model), mapping->GetOutput()), o->ModelOutput);
    }
    return 0;
  };
}

Runner DeclareBlend(CLI::App& command)
{
  struct Options
  {
    std::string Target, Source, Lattice, Output;
    BeltOptions Belt;
    bool Quiet = false;
  };
  auto o = std::make_shared<Options>();
  AddFile(command, "--target", o->Target, "the target's detail (UV, Detail)");
  AddFile(command, "--source", o->Source, "the source detail mapped onto the target's UV");
  AddFile(command, "--lattice", o->Lattice, "the target's base surface");
  AddFile(command, "--output", o->Output, "the blended points");
  o->Belt.Declare(command);
  AddQuiet(command, o->Quiet);
  return [o] {
    const auto target = ReadInput(o->Target);
    const auto source = ReadInput(o->Source);
    const auto lattice = ReadInput(o->Lattice);
    vtkNew<vtkGeometricDetailBlend> blend;
    blend->SetInputData(target);
    blend->SetSourceDetailData(source);
    blend->SetLatticeData(lattice);
    o->Belt.Apply(blend.GetPointer());
    RunStageAndWrite("blend", blend, target, o->Quiet, o->Output);
    return 0;
  };
}

Runner DeclareTransfer(CLI::App& command)
{
  struct Options
  {
    vtkNew<vtkGeometricDetailTransfer> Transfer;
    std::string Source, Target, Output, Lattice, SourceFeatures, TargetFeatures;
    int Levels = Transfer->GetNumberOfLevels();
    double Smoothing = Transfer->GetSmoothing();
    double Scale = Transfer->GetDetailScale();
    BeltOptions Regions;
    bool Belt = false, Quiet = false;
  };
  auto o = std::make_shared<Options>();
  AddFile(command, "--source", o->Source, "the source patch with UV");
  AddFile(command, "--target", o->Target, "the target patch with UV");
  AddDataFile(command, "--output", o->Output, "the target with the source's detail");
  AddDataFile(command, "--lattice", o->Lattice, "the target's base surface", false);
  Bounded(
    AddInteger(command, "--levels", o->Levels, "levels of both base surfaces: finer detail moves"),
    1, 12);
  Bounded(AddNumber(command, "--smoothing", o->Smoothing,
            "of both base surfaces: a bump narrower than a span then moves whole", "S"),
    0, 1e6);
  AddNumber(command, "--scale", o->Scale, "detail scale (0: from the base surfaces' sizes)", "W");
  auto* sourceFeatures = AddOptionalFile(
    command, "--source-features", o->SourceFeatures, "feature points on the source, in order");
  AddOptionalFile(command, "--target-features", o->TargetFeatures,
    "the points they go to on the target, in the same order")
    ->needs(sourceFeatures);
  sourceFeatures->needs("--target-features");
  command.add_flag("--belt", o->Belt,
    "blend into the target's detail across the default belt (or the regions below)");
  o->Regions.Declare(command);
  AddQuiet(command, o->Quiet);
  return [o] {
    const auto source = ReadInput(o->Source);
    const auto target = ReadInput(o->Target);
    vtkGeometricDetailTransfer* transfer = o->Transfer;
    transfer->SetInputData(source);
    transfer->SetTargetData(target);
    transfer->SetNumberOfLevels(o->Levels);
    transfer->SetSmoothing(o->Smoothing);
    transfer->SetDetailScale(o->Scale);
    if (!o->SourceFeatures.empty())
    {
      transfer->SetSourceFeaturesData(ReadInput(o->SourceFeatures));
      transfer->SetTargetFeaturesData(ReadInput(o->TargetFeatures));
    }
    if (o->Belt || o->Regions.Given())
    {
      transfer->UseBeltOn();
      o->Regions.Apply(transfer);
    }
    RunStageAndWrite("transfer", transfer, source, o->Quiet, o->Output, o->Lattice);
    return 0;
  };
}

Runner DeclareMix(CLI::App& command)
{
  struct Options
  {
    vtkNew<vtkGeometricDetailMix> Mix;
    std::string Target, First, Second, Output;
    double Weight = Mix->GetWeight();
    int Levels = Mix->GetNumberOfLevels();
    double Smoothing = Mix->GetSmoothing();
    double FirstScale = Mix->GetFirstDetailScale(), SecondScale = Mix->GetSecondDetailScale();
    bool Quiet = false;
  };
  auto o = std::make_shared<Options>();
  AddFile(command, "--target", o->Target, "the target patch with UV");
  AddFile(command, "--first", o->First, "the first source patch with UV");
  AddFile(command, "--second", o->Second, "the second source patch with UV");
  AddFile(command, "--output", o->Output, "the target with the mixed detail");
  Bounded(
    AddNumber(command, "--weight", o->Weight, "share of the first source's detail", "A"), 0, 1);
  Bounded(AddInteger(command, "--levels", o->Levels, "levels of the base surfaces"), 1, 12);
  Bounded(AddNumber(command, "--smoothing", o->Smoothing,
            "of the three base surfaces: a bump narrower than a span then moves whole", "S"),
    0, 1e6);
  AddNumber(command, "--first-scale", o->FirstScale,
    "the first source's detail scale (0: from the sizes)", "W1");
  AddNumber(command, "--second-scale", o->SecondScale,
    "the second source's detail scale (0: from the sizes)", "W2");
  AddQuiet(command, o->Quiet);
  return [o] {
    const auto target = ReadInput(o->Target);
    const auto first = ReadInput(o->First);
    const auto second = ReadInput(o->Second);
    vtkGeometricDetailMix* mix = o->Mix;
    mix->SetInputData(target);
    mix->SetFirstSourceData(first);
    mix->SetSecondSourceData(second);
    mix->SetWeight(o->Weight);
    mix->SetNumberOfLevels(o->Levels);
    mix->SetSmoothing(o->Smoothing);
    mix->SetFirstDetailScale(o->FirstScale);
    mix->SetSecondDetailScale(o->SecondScale);
    RunStageAndWrite("mix", mix, target, o->Quiet, o->Output);
    return 0;
  };
}

} // namespace pointdetail::cli
