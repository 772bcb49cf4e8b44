// The list of subcommands with their help, as `pointdetail --help` shows it.
#include "Commands.h"

namespace pointdetail::cli
{

const std::vector<Command>& AllCommands()
{
  static const std::vector<Command> commands = {
    { "run", "the whole pipeline on a model: select, parameterize, fit, extract, edit, transfer",
      "  --input FILE        the model (default: the Stanford bunny from CGAL's sample data)\n"
      "  --output DIR        where results, PNG renderings and timings go (default: "
      "pointdetail-run)\n"
      "  --seed X,Y,Z        centre of the patch (default: chosen on the model)\n"
      "  --radius R          geodesic radius of the patch (default: 0.25 of the model's diagonal)\n"
      "  --levels N          levels of the base surface (default 4)\n"
      "  --simplified N      points solved by the hybrid parameterization (default: a fifth, at "
      "most 20000)\n"
      "  --no-render         skip the PNG renderings\n"
      "  --image-size N      width and height of the renderings in pixels (default 800)\n"
      "  --quiet             no progress on stderr\n",
      RunMainJob },
    { "gallery", "every editing operator on a patch of a model, rendered to PNG",
      "  --input FILE        the model (default: the Stanford bunny from CGAL's sample data)\n"
      "  --output DIR        where the images go (default: pointdetail-gallery)\n"
      "  --seed X,Y,Z        centre of the patch (default: chosen on the model)\n"
      "  --radius R          geodesic radius of the patch (default: 0.25 of the model's diagonal)\n"
      "  --image-size N      width and height of the images in pixels (default 600)\n"
      "  --quiet             no progress on stderr\n",
      RunGallery },
    { "loops",
      "a mesh's patch as a bare point cloud, with the polar loop, the reconstructed rim's and the "
      "reconstructed surface's, judged by its faces; rendered",
      "  --input FILE        the mesh (default: the Stanford bunny from CGAL's sample data)\n"
      "  --output DIR        where the images go (default: pointdetail-loops)\n"
      "  --seed X,Y,Z        centre of the patch (default: chosen on the model)\n"
      "  --radius R          geodesic radius of the patch (default: 0.12 of the model's diagonal)\n"
      "  --image-size N      width and height of the images in pixels (default 600)\n"
      "  --quiet             no progress on stderr\n",
      RunLoops },
    { "transplant",
      "a patch of one model replaces a region of another, blended at the rim; rendered",
      "  --model FILE  --seed X,Y,Z  [--radius R]        the region to replace\n"
      "  --donor FILE  --donor-seed X,Y,Z  [--donor-radius R]   the patch that replaces it\n"
      "  --output DIR        results and renderings (default: pointdetail-transplant)\n"
      "  --levels N          levels of the base surfaces (default 3): finer detail moves\n"
      "  --belt B            width of the blending belt in the parameter domain (default 0.15)\n"
      "  --image-size N      (default 500)   --no-render   --quiet\n",
      RunTransplant },
    { "select", "cut a disk-like patch around a seed point (geodesic radius)",
      "  --input FILE  --output FILE\n"
      "  --seed X,Y,Z            the nearest point is the seed\n"
      "  --radius R              geodesic radius\n"
      "  --neighbors K           k-nearest-neighbour graph (default 10)\n"
      "  --no-widen              fail rather than try wider neighbourhoods when the rim does not "
      "close\n"
      "  --rim-only              on a point cloud, select by the rim alone instead of following "
      "the\n"
      "                          faces of a surface reconstructed through the points\n"
      "  --polar-loop            on a point cloud selected by its rim, order the rim by polar "
      "angle\n"
      "                          instead of taking the boundary of a surface reconstructed over "
      "it\n"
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
    { "transfer", "transfer the detail of a source patch onto a target patch (both with UV)",
      "  --source FILE  --target FILE  --output FILE  [--lattice FILE (the target's base)]\n"
      "  --levels N               levels of both base surfaces: finer detail moves (default 4)\n"
      "  --scale W                detail scale (default 0: from the base surfaces' sizes)\n"
      "  --source-features FILE --target-features FILE   feature points, paired in order\n"
      "  --belt                   blend into the target's detail across the default belt, or\n"
      "  --effective U0,U1,V0,V1 --filter U0,U1,V0,V1 | --disk CU,CV,A,F   the belt's regions\n",
      RunTransfer },
    { "mix", "a weighted combination of two sources' details on one target (all with UV)",
      "  --target FILE  --first FILE  --second FILE  --output FILE\n"
      "  --weight A               share of the first source's detail (default 0.5)\n"
      "  --levels N               levels of the base surfaces (default 4)\n"
      "  --first-scale W1 --second-scale W2   detail scales (default 0: from the sizes)\n",
      RunMix },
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
      "  --angle DEGREES  --radius R  [--falloff F (default 0.7)]  [--axis X,Y,Z (default: the "
      "normal)]\n"
      "  --level L        halvings of the lattice to act on (default -1: from the falloff band)\n",
      RunTwist },
    { "stretch", "move a handle on the base surface, by a vector or along a path",
      "  --lattice FILE  --output FILE  --handle X,Y,Z\n"
      "  --move DX,DY,DZ | --path FILE (points in order)  --radius R  [--falloff F (default 0.7)]\n"
      "  --level L        halvings of the lattice to act on (default -1: from the falloff band)\n",
      RunStretch },
    { "paste", "paste a patch onto a host so that it rides on the host's base surface",
      "  --patch FILE  --host FILE (with UV)  --lattice FILE (the host's)  --output FILE\n"
      "  --host-output FILE     the host without the points the patch covers\n"
      "  --search-radius F      host points searched within F times the patch's radius (default "
      "1.5)\n"
      "  --coverage-radius F    patch spacings around a host point looked at (default 2.5)\n"
      "  --coverage-gap DEG     widest angular gap that still counts as covered (default 135)\n"
      "  --coverage-angle DEG   largest angle of a covered point's base normal to the plane's "
      "(default 60)\n",
      RunPaste },
    { "resample",
      "fill the holes an edit opened, thin where it piled points up (on the deformed lattice)",
      "  --input FILE (UV, Detail)  --original FILE (lattice)  --deformed FILE (lattice)  --output "
      "FILE\n"
      "  --insertion-ratio R    split edges longer than R times the original local length (default "
      "1)\n"
      "  --thinning-ratio R     thin points closer than R times their original spacing (default "
      "0.6)\n"
      "  --passes N             refinement passes (default 8)\n",
      RunResample },
  };
  return commands;
}

} // namespace pointdetail::cli
