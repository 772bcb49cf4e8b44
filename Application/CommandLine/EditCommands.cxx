// The subcommands that edit a base surface lattice, or paste or resample a detailed patch, on
// files. Their defaults are the filters' own (read from a new filter).
#include "CommandOptions.h"
#include "CommandSupport.h"
#include "Commands.h"
#include "PatchWriteBack.h"
#include "StageReporter.h"

#include "vtkBaseSurfaceDirectFFD.h"
#include "vtkBaseSurfaceSculpt.h"
#include "vtkBaseSurfaceStretch.h"
#include "vtkBaseSurfaceTwist.h"
#include "vtkDetailResample.h"
#include "vtkPatchPaste.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <memory>

namespace pointdetail::cli
{

namespace
{
// the lattice edited, where it goes, and the handle an edit acts at
struct LatticeEdit
{
  std::string Lattice, Output;
  bool Quiet = false;

  void Declare(CLI::App& command)
  {
    AddFile(command, "--lattice", this->Lattice, "the base surface's control lattice");
    AddDataFile(command, "--output", this->Output, "the edited lattice");
  }
  // runs `edit` (its input set here) and writes its output
  void Run(const char* stage, vtkPolyDataAlgorithm* edit) const
  {
    const auto lattice = ReadInput(this->Lattice);
    edit->SetInputData(lattice);
    RunStageAndWrite(stage, edit, lattice, this->Quiet, this->Output);
  }
};

// a handle edit's region: its radius, the falloff within it, the level acted on
template <typename Filter>
void DeclareRegion(CLI::App& command, double& radius, double& falloff, int& level, Filter* filter)
{
  radius = filter->GetRadius();
  falloff = filter->GetFalloff();
  level = filter->GetLevel();
  AddNumber(command, "--radius", radius, "radius of the region that follows the handle", "R");
  AddNumber(command, "--falloff", falloff,
    "where within the radius the edit starts to fade (a fraction of it)", "F");
  AddInteger(command, "--level", level,
    "halvings of the lattice to act on (-1: from the falloff band)", "L");
}
} // namespace

Runner DeclareDirectFFD(CLI::App& command)
{
  struct Options
  {
    LatticeEdit Edit;
    std::string Constraints;
  };
  auto o = std::make_shared<Options>();
  o->Edit.Declare(command);
  AddFile(command, "--constraints", o->Constraints,
    "points = targets; point array UV = the surface points to move; optional point array "
    "Pinned (non-zero: the surface point stays)");
  AddQuiet(command, o->Edit.Quiet);
  return [o] {
    vtkNew<vtkBaseSurfaceDirectFFD> ffd;
    ffd->SetConstraintsData(ReadInput(o->Constraints));
    o->Edit.Run("direct FFD", ffd);
    return 0;
  };
}

Runner DeclareSculpt(CLI::App& command)
{
  struct Options
  {
    vtkNew<vtkBaseSurfaceSculpt> Sculpt;
    LatticeEdit Edit;
    std::string Stroke;
    double Strength = Sculpt->GetStrength(), Width = Sculpt->GetWidth();
    double EndFalloff = Sculpt->GetEndFalloff();
    int Level = Sculpt->GetLevel();
  };
  auto o = std::make_shared<Options>();
  o->Edit.Declare(command);
  AddFile(command, "--stroke", o->Stroke, "the stroke: points in order");
  AddNumber(command, "--strength", o->Strength,
    "push along the normal (or a Displacement point array on the stroke)", "S");
  AddNumber(command, "--width", o->Width, "width of the bent swath; chooses the level", "W");
  AddInteger(
    command, "--level", o->Level, "halvings of the lattice to act on (-1: from --width)", "L");
  AddNumber(command, "--end-falloff", o->EndFalloff,
    "fraction of the stroke over which each end ramps up", "F");
  AddQuiet(command, o->Edit.Quiet);
  return [o] {
    vtkBaseSurfaceSculpt* sculpt = o->Sculpt;
    sculpt->SetStrokeData(ReadInput(o->Stroke));
    sculpt->SetStrength(o->Strength);
    sculpt->SetWidth(o->Width);
    sculpt->SetLevel(o->Level);
    sculpt->SetEndFalloff(o->EndFalloff);
    o->Edit.Run("sculpt", sculpt);
    return 0;
  };
}

Runner DeclareTwist(CLI::App& command)
{
  struct Options
  {
    vtkNew<vtkBaseSurfaceTwist> Twist;
    LatticeEdit Edit;
    std::vector<double> Handle, Axis;
    double Angle = 0.0, Radius = 0.0, Falloff = 0.0;
    int Level = 0;
  };
  auto o = std::make_shared<Options>();
  o->Edit.Declare(command);
  AddNumbers(command, "--handle", o->Handle, "X,Y,Z", "the handle point", 3)->required();
  AddNumber(command, "--angle", o->Angle, "the turn at the handle", "DEGREES")->required();
  DeclareRegion(command, o->Radius, o->Falloff, o->Level, o->Twist.GetPointer());
  AddNumbers(command, "--axis", o->Axis, "X,Y,Z",
    "the axis turned about (default: the base surface's normal at the handle)", 3);
  AddQuiet(command, o->Edit.Quiet);
  return [o] {
    if (o->Angle == 0.0)
    {
      throw UsageError("--angle 0 turns nothing");
    }
    vtkBaseSurfaceTwist* twist = o->Twist;
    twist->SetHandlePoint(o->Handle[0], o->Handle[1], o->Handle[2]);
    twist->SetAngle(o->Angle);
    twist->SetRadius(o->Radius);
    twist->SetFalloff(o->Falloff);
    twist->SetLevel(o->Level);
    if (!o->Axis.empty())
    {
      twist->SetAxis(o->Axis[0], o->Axis[1], o->Axis[2]);
    }
    o->Edit.Run("twist", twist);
    return 0;
  };
}

Runner DeclareStretch(CLI::App& command)
{
  struct Options
  {
    vtkNew<vtkBaseSurfaceStretch> Stretch;
    LatticeEdit Edit;
    std::vector<double> Handle, Move;
    std::string Path;
    double Radius = 0.0, Falloff = 0.0;
    int Level = 0;
  };
  auto o = std::make_shared<Options>();
  o->Edit.Declare(command);
  AddNumbers(command, "--handle", o->Handle, "X,Y,Z", "the handle point", 3)->required();
  auto* move = AddNumbers(command, "--move", o->Move, "DX,DY,DZ", "where the handle moves by", 3);
  AddOptionalFile(command, "--path", o->Path, "or the path it moves along: points in order")
    ->excludes(move);
  DeclareRegion(command, o->Radius, o->Falloff, o->Level, o->Stretch.GetPointer());
  AddQuiet(command, o->Edit.Quiet);
  return [o] {
    if (o->Move.empty() && o->Path.empty())
    {
      throw UsageError("--move or --path is required");
    }
    vtkBaseSurfaceStretch* stretch = o->Stretch;
    stretch->SetHandlePoint(o->Handle[0], o->Handle[1], o->Handle[2]);
    if (!o->Path.empty())
    {
      stretch->SetPathData(ReadInput(o->Path));
    }
    else
    {
      stretch->SetMove(o->Move[0], o->Move[1], o->Move[2]);
    }
    stretch->SetRadius(o->Radius);
    stretch->SetFalloff(o->Falloff);
    stretch->SetLevel(o->Level);
    o->Edit.Run("stretch", stretch);
    return 0;
  };
}

Runner DeclarePaste(CLI::App& command)
{
  struct Options
  {
    vtkNew<vtkPatchPaste> Paste;
    std::string Patch, Host, Lattice, Output, HostOutput;
    double SearchRadius = Paste->GetSearchRadiusFactor();
    double CoverageRadius = Paste->GetCoverageRadius();
    double CoverageGap = Paste->GetCoverageGap(), CoverageAngle = Paste->GetCoverageAngle();
    bool Quiet = false;
  };
  auto o = std::make_shared<Options>();
  AddFile(command, "--patch", o->Patch, "the patch to paste, where it lands");
  AddFile(command, "--host", o->Host, "the host patch with UV");
  AddFile(command, "--lattice", o->Lattice, "the host's base surface");
  AddDataFile(
    command, "--output", o->Output, "the pasted patch, with its detail over the host's base");
  AddDataFile(
    command, "--host-output", o->HostOutput, "the host without the points the patch covers", false);
  AddNumber(command, "--search-radius", o->SearchRadius,
    "host points searched within this multiple of the patch's radius", "F");
  AddNumber(command, "--coverage-radius", o->CoverageRadius,
    "patch spacings around a host point looked at", "F");
  AddNumber(command, "--coverage-gap", o->CoverageGap,
    "widest angular gap that still counts as covered", "DEGREES");
  AddNumber(command, "--coverage-angle", o->CoverageAngle,
    "largest angle of a covered point's base normal to the patch's plane", "DEGREES");
  AddQuiet(command, o->Quiet);
  return [o] {
    const auto patch = ReadInput(o->Patch);
    vtkPatchPaste* paste = o->Paste;
    paste->SetInputData(patch);
    paste->SetHostData(ReadInput(o->Host));
    paste->SetLatticeData(ReadInput(o->Lattice));
    paste->SetSearchRadiusFactor(o->SearchRadius);
    paste->SetCoverageRadius(o->CoverageRadius);
    paste->SetCoverageGap(o->CoverageGap);
    paste->SetCoverageAngle(o->CoverageAngle);
    RunStageAndWrite("paste", paste, patch, o->Quiet, o->Output, o->HostOutput);
    return 0;
  };
}

Runner DeclareResample(CLI::App& command)
{
  struct Options
  {
    vtkNew<vtkDetailResample> Resample;
    std::string Input, Original, Deformed, Output, Model, ModelOutput;
    double InsertionRatio = Resample->GetInsertionRatio();
    double ThinningRatio = Resample->GetThinningRatio();
    int Passes = Resample->GetMaximumPasses();
    bool Quiet = false;
  };
  auto o = std::make_shared<Options>();
  AddFile(command, "--input", o->Input, "the patch with UV and Detail");
  AddFile(command, "--original", o->Original, "the lattice the detail was extracted on");
  AddFile(command, "--deformed", o->Deformed, "the edited lattice");
  AddDataFile(command, "--output", o->Output, "the resampled detailed patch on the edited lattice");
  AddNumber(command, "--insertion-ratio", o->InsertionRatio,
    "split edges longer than this times the original local length", "R");
  AddNumber(command, "--thinning-ratio", o->ThinningRatio,
    "thin points closer than this times their original spacing", "R");
  Bounded(AddInteger(command, "--passes", o->Passes, "refinement passes"), 1, 32);
  AddModelWriteBack(command, o->Model, o->ModelOutput);
  AddQuiet(command, o->Quiet);
  return [o] {
    const auto input = ReadInput(o->Input);
    vtkDetailResample* resample = o->Resample;
    resample->SetInputData(input);
    resample->SetOriginalLatticeData(ReadInput(o->Original));
    resample->SetDeformedLatticeData(ReadInput(o->Deformed));
    resample->SetInsertionRatio(o->InsertionRatio);
    resample->SetThinningRatio(o->ThinningRatio);
    resample->SetMaximumPasses(o->Passes);
    RunStageAndWrite("resample", resample, input, o->Quiet, o->Output);
    if (!o->Model.empty())
    {
      // the thinned points leave the model, the inserted ones join it with interpolated fields
      std::string error;
      const auto model =
        io::WriteResampledPatchBack(ReadInput(o->Model), input, resample->GetOutput(), error);
      if (!model)
        throw CommandError(error);
      WriteOutput(model, o->ModelOutput);
    }
    return 0;
  };
}

} // namespace pointdetail::cli
