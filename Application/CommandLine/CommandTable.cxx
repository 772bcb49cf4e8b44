// The list of subcommands, as `pointdetail --help` shows it; each declares its own options.
#include "Commands.h"

namespace pointdetail::cli
{

const std::vector<Command>& AllCommands()
{
  static const std::vector<Command> commands = {
    { "run", "the whole pipeline on a model: select, parameterize, fit, extract, edit, transfer",
      DeclareMainJob },
    { "gallery", "every editing operator on a patch of a model, rendered to PNG", DeclareGallery },
    { "loops",
      "a mesh's patch as a bare point cloud, with the polar loop, the reconstructed rim's and the "
      "reconstructed surface's, judged by its faces; rendered",
      DeclareLoops },
    { "transplant",
      "a patch of one model replaces a region of another, blended at the rim; rendered",
      DeclareTransplant },
    { "select", "cut a disk-like patch around a seed point (geodesic radius)", DeclareSelect },
    { "parameterize", "meshless parameterization of a patch onto a rectangle (UV)",
      DeclareParameterize },
    { "fit", "multilevel B-spline base surface over UV (writes the lattice)", DeclareFit },
    { "extract", "geometric detail (r,s,t) of points over a lattice", DeclareExtract },
    { "map", "put detail back onto a (deformed or other) lattice", DeclareMap },
    { "blend", "blend a mapped detail into a target's detail across a C1 belt", DeclareBlend },
    { "transfer", "transfer the detail of a source patch onto a target patch (both with UV)",
      DeclareTransfer },
    { "mix", "a weighted combination of two sources' details on one target (all with UV)",
      DeclareMix },
    { "ffd", "direct FFD: move base surface points (by UV) exactly to targets", DeclareDirectFFD },
    { "sculpt", "bend the base surface along a stroke (hierarchical, width picks the level)",
      DeclareSculpt },
    { "twist", "twist the base surface around a handle point", DeclareTwist },
    { "stretch", "move a handle on the base surface, by a vector or along a path", DeclareStretch },
    { "paste", "paste a patch onto a host so that it rides on the host's base surface",
      DeclarePaste },
    { "resample",
      "fill the holes an edit opened, thin where it piled points up (on the deformed lattice)",
      DeclareResample },
  };
  return commands;
}

} // namespace pointdetail::cli
