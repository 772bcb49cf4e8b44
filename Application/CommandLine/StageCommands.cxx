// The subcommands that run one stage on files.
#include "CommandLineArguments.h"
#include "CommandSupport.h"
#include "Commands.h"
#include "StageReporter.h"

#include "vtkBaseSurfaceDirectFFD.h"
#include "vtkBaseSurfaceSculpt.h"
#include "vtkBaseSurfaceStretch.h"
#include "vtkBaseSurfaceTwist.h"
#include "vtkGeometricDetailBlend.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMeshlessParameterization.h"
#include "vtkMultilevelBSplineSurface.h"
#include "vtkPointPatchSelection.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <iostream>

namespace pointdetail::cli
{

namespace
{
void RunStage(StageReporter& reporter, const std::string& stage, vtkAlgorithm* algorithm, vtkPolyData* input)
{
  if (!reporter.Run(stage, algorithm, input->GetNumberOfPoints()))
  {
    throw CommandError("the " + stage + " stage failed (see the error above)");
  }
}
} // namespace

int RunSelect(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "input", "output", "seed", "radius", "neighbors", "selection-array" }, { "quiet" });
  const auto input = ReadInput(args.Required("input"));
  const std::string output = args.Required("output");
  vtkNew<vtkPointPatchSelection> selection;
  selection->SetInputData(input);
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
  std::cerr << "patch of " << selection->GetOutput()->GetNumberOfPoints() << " points written to " << output << "\n";
  return 0;
}

int RunParameterize(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "input", "output", "neighbors", "simplified", "bounds", "corners" }, { "fold-overs", "quiet" });
  const auto input = ReadInput(args.Required("input"));
  const std::string output = args.Required("output");
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputData(input);
  parameterization->SetNumberOfNeighbors(args.Integer("neighbors", parameterization->GetNumberOfNeighbors()));
  parameterization->SetSimplifiedPointCount(args.Integer("simplified", 0));
  if (args.Has("bounds"))
  {
    const auto b = args.Numbers("bounds", 4);
    parameterization->SetParameterBounds(b[0], b[1], b[2], b[3]);
  }
  if (args.Has("corners"))
  {
    const auto c = args.Numbers("corners", 4);
    parameterization->SetCorners(static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2]), static_cast<int>(c[3]));
  }
  parameterization->SetComputeFoldOvers(args.Has("fold-overs"));
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "parameterize", parameterization, input);
  WriteOutput(parameterization->GetOutput(), output);
  return 0;
}

int RunFit(const Arguments& arguments)
{
  const CommandLineArguments args(arguments, { "input", "lattice", "base", "levels", "initial-size" },
    { "simplified-subset", "quiet" });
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
  const CommandLineArguments args(arguments, { "input", "lattice", "output", "margin" }, { "no-projection", "quiet" });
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
  const CommandLineArguments args(arguments, { "input", "lattice", "output", "scale" }, { "quiet" });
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
  if (args.Has("disk"))
  {
    const auto d = args.Numbers("disk", 4);
    blend->SetRegionShapeToDisk();
    blend->SetCenter(d[0], d[1]);
    blend->SetEffectiveRadius(d[2]);
    blend->SetFilterRadius(d[3]);
  }
  else
  {
    if (args.Has("effective"))
    {
      const auto e = args.Numbers("effective", 4);
      blend->SetEffectiveRegion(e[0], e[1], e[2], e[3]);
    }
    if (args.Has("filter"))
    {
      const auto f = args.Numbers("filter", 4);
      blend->SetFilterRegion(f[0], f[1], f[2], f[3]);
    }
  }
  StageReporter reporter(args.Has("quiet"));
  RunStage(reporter, "blend", blend, target);
  WriteOutput(blend->GetOutput(), output);
  return 0;
}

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
  const CommandLineArguments args(
    arguments, { "lattice", "stroke", "output", "strength", "width", "level", "end-falloff" }, { "quiet" });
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
  const CommandLineArguments args(
    arguments, { "lattice", "output", "handle", "angle", "radius", "falloff", "axis", "level" }, { "quiet" });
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
  const CommandLineArguments args(
    arguments, { "lattice", "output", "handle", "move", "path", "radius", "falloff", "level" }, { "quiet" });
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

const std::vector<Command>& AllCommands()
{
  static const std::vector<Command> commands = {
    { "run", "the whole pipeline on a model: select, parameterize, fit, extract, edit, transfer",
      "  --input FILE        the model (default: the Stanford bunny from CGAL's sample data)\n"
      "  --output DIR        where results, PNG renderings and timings go (default: pointdetail-run)\n"
      "  --seed X,Y,Z        centre of the patch (default: chosen on the model)\n"
      "  --radius R          geodesic radius of the patch (default: 0.25 of the model's diagonal)\n"
      "  --levels N          levels of the base surface (default 4)\n"
      "  --simplified N      points solved by the hybrid parameterization (default: a fifth, at most 20000)\n"
      "  --no-render         skip the PNG renderings\n"
      "  --image-size N      width and height of the renderings in pixels (default 800)\n"
      "  --quiet             no progress on stderr\n",
      RunMainJob },
    { "select", "cut a disk-like patch around a seed point (geodesic radius)",
      "  --input FILE  --output FILE\n"
      "  --seed X,Y,Z            the nearest point is the seed\n"
      "  --radius R              geodesic radius\n"
      "  --neighbors K           k-nearest-neighbour graph (default 10)\n"
      "  --selection-array NAME  select the points marked in this array instead\n",
      RunSelect },
    { "parameterize", "meshless parameterization of a patch onto a rectangle (UV)",
      "  --input FILE  --output FILE\n"
      "  --neighbors K        neighbourhood size (default 10)\n"
      "  --simplified N       solve only about N points, embed the rest (default 0: all)\n"
      "  --bounds U0,U1,V0,V1 the rectangle (default 0,1,0,1)\n"
      "  --corners A,B,C,D    BoundaryIndex of the corners (default: chosen)\n"
      "  --fold-overs         count fold-overs into the output's field data\n",
      RunParameterize },
    { "fit", "multilevel B-spline base surface over UV (writes the lattice)",
      "  --input FILE  --lattice FILE  [--base FILE: the base surface at every point]\n"
      "  --levels N           number of levels (default 5)\n"
      "  --initial-size M[,N] spans of the coarsest lattice (default 2)\n"
      "  --simplified-subset  fit only the points of the Simplified array\n",
      RunFit },
    { "extract", "geometric detail (r,s,t) of points over a lattice",
      "  --input FILE  --lattice FILE  --output FILE\n"
      "  --no-projection      keep each point's own (u,v) instead of its foot point\n"
      "  --margin SPANS       how far a foot point may leave the domain (default 0.5)\n",
      RunExtract },
    { "map", "put detail back onto a (deformed or other) lattice",
      "  --input FILE  --lattice FILE  --output FILE\n"
      "  --scale W            detail scale (default 1)\n",
      RunMap },
    { "blend", "blend a mapped detail into a target's detail across a C1 belt",
      "  --target FILE  --source FILE  --lattice FILE  --output FILE\n"
      "  --effective U0,U1,V0,V1  rectangle where the source detail is taken whole\n"
      "  --filter U0,U1,V0,V1     rectangle outside which the target is unchanged\n"
      "  --disk CU,CV,A,F         disks instead: centre, effective and filter radii\n",
      RunBlend },
    { "ffd", "direct FFD: move base surface points (by UV) exactly to targets",
      "  --lattice FILE  --constraints FILE  --output FILE\n"
      "  constraints: points = targets, point array UV = the surface points to move,\n"
      "  optional point array Pinned (non-zero: the surface point stays)\n",
      RunDirectFFD },
    { "sculpt", "bend the base surface along a stroke (hierarchical, width picks the level)",
      "  --lattice FILE  --stroke FILE  --output FILE\n"
      "  --strength S     push along the normal (default 0.1; or a Displacement point array)\n"
      "  --width W        width of the bent swath (default 0.2), chooses the level\n"
      "  --level L        halvings of the lattice to act on (default -1: from --width)\n"
      "  --end-falloff F  fraction of the stroke over which each end ramps up (default 0.2)\n",
      RunSculpt },
    { "twist", "twist the base surface around a handle point",
      "  --lattice FILE  --output FILE  --handle X,Y,Z\n"
      "  --angle DEGREES  --radius R  [--falloff F (default 0.7)]  [--axis X,Y,Z (default: the normal)]\n"
      "  --level L        halvings of the lattice to act on (default -1: from the falloff band)\n",
      RunTwist },
    { "stretch", "move a handle on the base surface, by a vector or along a path",
      "  --lattice FILE  --output FILE  --handle X,Y,Z\n"
      "  --move DX,DY,DZ | --path FILE (points in order)  --radius R  [--falloff F (default 0.7)]\n"
      "  --level L        halvings of the lattice to act on (default -1: from the falloff band)\n",
      RunStretch },
  };
  return commands;
}

} // namespace pointdetail::cli
