<ServerManagerConfiguration>
  <ProxyGroup name="sources">

    <SourceProxy name="PointDetailXMLPolyDataReader" class="vtkPointDetailXMLPolyDataReader"
                 label="PointDetail XML PolyData Reader">
      <Documentation short_help="Read VTK XML polydata (.vtp) in every data mode, on any expat.">
        VTK's XML polydata reader, with expat's reparse deferral switched off: files in appended
        mode (ParaView's and VTK's default) read on an expat that defers reparsing (expat 2.6,
        Debian 12's 2.5.0-1+deb12u5), where ParaView's own reader fails with "not well-formed
        (invalid token)". Records the file's point count in field data FilePointCount.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .vtp file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="vtp" file_description="VTK PolyData Files (PointDetail, any expat)"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="PointDetailXMLPPolyDataReader" class="vtkPointDetailXMLPPolyDataReader"
                 label="PointDetail XML PPolyData Reader">
      <Documentation short_help="Read parallel VTK XML polydata (.pvtp) in every data mode, on any expat.">
        VTK's parallel XML polydata reader whose summary and piece files are read with expat's
        reparse deferral switched off, as by the PointDetail XML PolyData Reader; each process reads its
        share of the pieces.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .pvtp file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="pvtp" file_description="Parallel VTK PolyData Files (PointDetail, any expat)"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ScanReader" class="vtkScanReader" label="PointDetail Scan Reader">
      <Documentation short_help="Read a point cloud from LAS, E57, PCD, PTS, PTX, XYZ/TXT/CSV or VTP.">
        Reads the point clouds scanners write: LAS 1.0 to 1.4 (point formats 0 to 10, variable-
        length records kept; LAZ is refused with how to convert it), E57 (every scan, moved by its
        pose), PCD 0.7 (ascii, binary,
        binary_compressed), Leica PTS and PTX (each scan's transform applied), text columns (a
        header line or Columns names them) and VTK XML polydata. Gives double points with a vertex
        cell each, and every field of the file as a named point array: Colors (uint8 RGB),
        Intensity, Normals, Classification, GPSTime, ReturnNumber and the rest under their own
        names.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The scan file.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Columns" command="SetColumns" number_of_elements="1" default_values="">
        <Documentation>
          The names of a text file's columns, separated by commas ("x,y,z,r,g,b,intensity"; "_"
          skips one). Empty: from the file's header line, else from the number of values a line.
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="las laz e57 pcd pts ptx xyz txt asc csv off" file_description="Point cloud scans and OFF meshes (PointDetail)"/>
      </Hints>
    </SourceProxy>

  </ProxyGroup>
  <ProxyGroup name="filters">

    <SourceProxy name="PointSetRedistribution" class="vtkPointSetRedistribution"
                 label="Point Set Redistribution">
      <Documentation short_help="Share a point cloud or mesh out over the processes, in slabs.">
        Gives each process a slab of the points along the longest axis of their bounding box,
        of about equal counts, whatever piece each process holds (a reader giving the whole file
        to the first one): cells go whole with their first point, point data GlobalIds numbers
        the points. Sends the pieces in VTK's legacy binary form, where RedistributeDataSet's
        XML fails to parse on an expat that defers reparsing, and keeps points without cells.
        Fails when the input's FilePointCount says a piece was lost.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>A point cloud or a mesh, in any pieces.</Documentation>
      </InputProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="PointPatchSelection" class="vtkPointPatchSelection"
                 label="Point Patch Selection">
      <Documentation short_help="Cut a disk-like patch with an ordered boundary out of points.">
        Selects the geodesic disk of Radius around the point nearest to SeedPoint (or, with a
        SelectionArrayName, the points marked non-zero in that point array) and orders its rim
        into a closed counter-clockwise loop; on a mesh the patch is the part of its faces the
        seed is on and the loop their boundary. Writes OriginalIds, BoundaryIndex (-1 inside),
        Normals, GeodesicDistance and the field data SeedId (split over processes, vtkGhostType
        marks the copies of points another process owns); fails with a message when the patch
        is not disk-like.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>A point cloud or a mesh (normals are used when present).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SeedPoint" command="SetSeedPoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>The input point nearest to this position is the seed.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Geodesic radius of the patch around the seed.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="3" max="100"/>
        <Documentation>Nearest neighbours each point is connected to in the geodesic graph.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WidenNeighborhood" command="SetWidenNeighborhood" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>When the rim does not close with NumberOfNeighbors (a sparse or stretched sampling), try up to two wider neighbourhoods.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReconstructBoundary" command="SetReconstructBoundary" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>On a point cloud, the boundary loop is the outer boundary of a surface reconstructed over a band along the rim, which follows a winding rim (over an ear's base, round a bump) that the polar order skips or crosses. Unused on a mesh.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReconstructSurface" command="SetReconstructSurface" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>On a point cloud, reconstruct a surface through the points around the seed and let the patch follow its faces, as a mesh's patch follows its own: neighbours reaching across a thin part or a gap join no other sheet. The output then carries those faces. Where they give no disk, the rim decides.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumReconstructedPoints" command="SetMaximumReconstructedPoints" number_of_elements="1" default_values="50000">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The most points around the seed (the ball of the radius and the neighbours' margin) that ReconstructSurface reconstructs through; a larger ball is selected by its rim.</Documentation>
      </IdTypeVectorProperty>
      <StringVectorProperty name="SelectionArrayName" command="SetSelectionArrayName" number_of_elements="1" default_values="">
        <Documentation>A point array marking the patch (non-zero); empty for the geodesic disk.</Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="MultilevelBSplineSurface" class="vtkMultilevelBSplineSurface"
                 label="Multilevel B-Spline Surface">
      <Documentation short_help="Fit a multilevel B-spline base surface over UV.">
        Approximates the points by a bicubic B-spline surface f(u,v) over their UV parameters
        (Lee, Wolberg and Shin 1997). Output 0 is the lattice (control points, control net,
        LatticeDimensions and ParameterBounds); output 1 the base surface at every point.
      </Documentation>
      <OutputPort name="Lattice" index="0"/>
      <OutputPort name="Base Surface" index="1"/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="2"/>
        <Documentation>Parameterized points (point array UV).</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfLevels" command="SetNumberOfLevels" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="1" max="12"/>
        <Documentation>Levels of the hierarchy: fewer give a smoother base surface.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FitMethod" command="SetFitMethod" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Least Squares"/>
          <Entry value="2" text="Approximation (MBA)"/>
        </EnumerationDomain>
        <Documentation>How each level is fitted: the least-squares fit at its resolution (Automatic, up to a finest lattice of 16,384 spans, 128 x 128, and a point a span) or the paper's local approximation, whose coarse levels sink into the surface's curvature.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InitialLatticeSize" command="SetInitialLatticeSize" number_of_elements="2" default_values="2 2">
        <IntRangeDomain name="range" min="1 1" max="64 64"/>
        <Documentation>Spans of the coarsest lattice along u and v.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Smoothing" command="SetSmoothing" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Of the least-squares levels: the weight of the surface's third-derivative energy, in units of a level's spans. 0 = each level the best approximation at its resolution; a few hundredths (0.02, the transfer's default) make each level a low-pass, so that a feature narrower than a span stays in the detail whole.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FitOnSimplifiedSubset" command="SetFitOnSimplifiedSubset" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Fit only the points marked in the Simplified array.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutomaticBounds" command="SetAutomaticBounds" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Use the bounding rectangle of UV as the parameter domain.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ParameterBounds" command="SetParameterBounds" number_of_elements="4" default_values="0 1 0 1">
        <Documentation>Parameter domain (umin, umax, vmin, vmax) when AutomaticBounds is off.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="GeometricDetailExtraction" class="vtkGeometricDetailExtraction"
                 label="Geometric Detail Extraction">
      <Documentation short_help="Detail (r,s,t) of points over a base surface.">
        Writes Detail = (r,s,t) with p = f(u,v) + r f_u + s f_v + t n for every point.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>Points with UV.</Documentation>
      </InputProperty>
      <InputProperty name="Lattice" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The base surface lattice.</Documentation>
      </InputProperty>
      <IntVectorProperty name="ProjectToBaseSurface" command="SetProjectToBaseSurface" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Refer each point's detail to its foot point on the base surface.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DomainMargin" command="SetDomainMargin" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0" max="4"/>
        <Documentation>How far (in spans) a foot point may leave the parameter domain.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="GeometricDetailMapping" class="vtkGeometricDetailMapping"
                 label="Geometric Detail Mapping">
      <Documentation short_help="Put detail back onto a (deformed or other) base surface.">
        Moves every point to f'(u,v) + w (r f'_u + s f'_v + t n') on the lattice of input 1.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>Points with UV and Detail.</Documentation>
      </InputProperty>
      <InputProperty name="Lattice" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The base surface lattice to map onto.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="DetailScale" command="SetDetailScale" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="4"/>
        <Documentation>Scale of the detail (0: base surface, 1: as extracted).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="IncrementalUpdate" command="SetIncrementalUpdate" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Recompute only the points moved control points carry.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="MeshlessParameterization" class="vtkMeshlessParameterization"
                 label="Meshless Parameterization">
      <Documentation short_help="Map a disk-like point patch onto a rectangle.">
        Floater and Reimers meshless parameterization of a patch with a BoundaryIndex loop onto
        a rectangle, with the hybrid acceleration (solve a simplified subset, embed the rest).
        Writes UV and Simplified.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>A patch with the point array BoundaryIndex (from Point Patch Selection).</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="3" max="64"/>
        <Documentation>Candidate neighbours of each solved point.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="SimplifiedPointCount" command="SetSimplifiedPointCount" number_of_elements="1" default_values="0">
        <Documentation>Points solved by the hybrid scheme (0: all).</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="ParameterBounds" command="SetParameterBounds" number_of_elements="4" default_values="0 1 0 1">
        <Documentation>The rectangle (umin, umax, vmin, vmax).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Corners" command="SetCorners" number_of_elements="4" default_values="-1 -1 -1 -1">
        <Documentation>BoundaryIndex of the four corners, or -1 to choose them.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeFoldOvers" command="SetComputeFoldOvers" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Measure fold-overs into the field data.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SolveOverMeshFaces" command="SetSolveOverMeshFaces" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>With faces that make a disk bounded by the loop: solve the mean value combinations over them (no face folds).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SolveOverTriangulation" command="SetSolveOverTriangulation" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Without faces: triangulate the solved points (Delaunay in UV, edges flipped to follow the surface) and solve again over those triangles (none folds).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UntangleMeshFaces" command="SetUntangleMeshFaces" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>With faces: move the points around faces folded over in UV by local Tutte steps.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UntanglePointCloud" command="SetUntanglePointCloud" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Without faces: the same for the Delaunay triangles of UV flipped against the normals.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="GeometricDetailBlend" class="vtkGeometricDetailBlend"
                 label="Geometric Detail Blend">
      <Documentation short_help="Blend a mapped detail into a target across a C1 belt.">
        N' = N~ + (1 - F) D_N + F D_M with a C1 blending function F over the parameter domain.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The target points with UV and Detail.</Documentation>
      </InputProperty>
      <InputProperty name="SourceDetail" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The detail to blend in: points with UV and Detail.</Documentation>
      </InputProperty>
      <InputProperty name="Lattice" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The target's base surface lattice.</Documentation>
      </InputProperty>
      <IntVectorProperty name="RegionShape" command="SetRegionShape" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Rectangle"/>
          <Entry value="1" text="Disk"/>
        </EnumerationDomain>
        <Documentation>Shape of the effective and filter regions.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EffectiveRegion" command="SetEffectiveRegion" number_of_elements="4" default_values="0.3 0.7 0.3 0.7">
        <Documentation>Rectangle where F = 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FilterRegion" command="SetFilterRegion" number_of_elements="4" default_values="0.1 0.9 0.1 0.9">
        <Documentation>Rectangle outside which F = 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="2" default_values="0.5 0.5">
        <Documentation>Centre of the disks.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EffectiveRadius" command="SetEffectiveRadius" number_of_elements="1" default_values="0.2">
        <Documentation>Radius where F = 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FilterRadius" command="SetFilterRadius" number_of_elements="1" default_values="0.4">
        <Documentation>Radius outside which F = 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SourceDetailScale" command="SetSourceDetailScale" number_of_elements="1" default_values="1">
        <Documentation>Scale of the blended-in detail.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="BaseSurfaceDirectFFD" class="vtkBaseSurfaceDirectFFD"
                 label="Base Surface Direct FFD">
      <Documentation short_help="Move base surface points exactly to targets (minimum-norm lattice change).">
        Direct manipulation of free-form deformation (Hsu, Hughes and Kaufman 1992) on a lattice.
        Input 1: target points with the UV of the surface points to move (and an optional Pinned array).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The base surface lattice.</Documentation>
      </InputProperty>
      <InputProperty name="Constraints" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>Targets: points with UV (and optionally Pinned).</Documentation>
      </InputProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="BaseSurfaceSculpt" class="vtkBaseSurfaceSculpt" label="Base Surface Sculpt">
      <Documentation short_help="Bend a base surface along a stroke at the level that matches its width.">
        Hierarchical sculpting: the stroke's displacement is built on a coarser lattice and refined
        exactly onto the base lattice. Input 1: the stroke points in order (optional UV, Displacement).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The base surface lattice.</Documentation>
      </InputProperty>
      <InputProperty name="Stroke" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The stroke: points in order along it.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Strength" command="SetStrength" number_of_elements="1" default_values="0.1">
        <Documentation>Push along the normal (surface units).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Width" command="SetWidth" number_of_elements="1" default_values="0.2">
        <Documentation>Width of the bent swath; chooses the level when Level is -1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Level" command="SetLevel" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="16"/>
        <Documentation>Halvings of the lattice the stroke acts on (-1: from Width).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EndFalloff" command="SetEndFalloff" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Documentation>Fraction of the stroke over which each end ramps up.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="BaseSurfaceTwist" class="vtkBaseSurfaceTwist" label="Base Surface Twist">
      <Documentation short_help="Twist a base surface around a handle point.">
        Rotates the lattice around an axis through the handle (the normal there, or Axis) by Angle,
        falling to zero at Radius with a C1 profile.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The base surface lattice.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="HandlePoint" command="SetHandlePoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>The handle (projected onto the surface).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Angle" command="SetAngle" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-360" max="360"/>
        <Documentation>Angle in degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="1">
        <Documentation>Radius of the region that turns.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Falloff" command="SetFalloff" number_of_elements="1" default_values="0.7">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>Fraction of the radius over which the angle falls to zero.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Level" command="SetLevel" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="16"/>
        <Documentation>Halvings of the lattice the edit is made on (-1: from the falloff band).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Axis" command="SetAxis" number_of_elements="3" default_values="0 0 0">
        <Documentation>Rotation axis; 0 0 0 = the normal at the handle.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="BaseSurfaceStretch" class="vtkBaseSurfaceStretch" label="Base Surface Stretch">
      <Documentation short_help="Move a handle on a base surface; the surrounding surface follows.">
        Translates the lattice at the handle by Move (or drags it along a path, input 1), fading out
        to Radius with a C1 profile.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The base surface lattice.</Documentation>
      </InputProperty>
      <InputProperty name="Path" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Optional path: points in order, the first where the handle starts.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="HandlePoint" command="SetHandlePoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>The handle (projected onto the surface).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Move" command="SetMove" number_of_elements="3" default_values="0 0 0">
        <Documentation>How the handle moves (without a path).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="1">
        <Documentation>Radius of the region that follows.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Falloff" command="SetFalloff" number_of_elements="1" default_values="0.7">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>Fraction of the radius over which the motion fades.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Level" command="SetLevel" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="16"/>
        <Documentation>Halvings of the lattice the edit is made on (-1: from the falloff band).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="PatchPaste" class="vtkPatchPaste" label="Patch Paste">
      <Documentation short_help="Paste a patch onto a host so that it rides on the host's base surface.">
        Expresses the patch (placed on the host) as detail (u, v, r, s, t) over the host's base
        surface: the region it covers is found by a search around it and a coverage test in the reference
        plane of that region, the correspondence by projection onto that plane. Output 0 is the
        patch with UV and Detail, output 1 the host without the points the patch covers.
      </Documentation>
      <OutputPort name="Pasted Patch" index="0"/>
      <OutputPort name="Uncovered Host" index="1"/>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The patch to paste, placed where it should land.</Documentation>
      </InputProperty>
      <InputProperty name="Host" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The host points with UV (and Detail).</Documentation>
      </InputProperty>
      <InputProperty name="Lattice" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The host's base surface lattice.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SearchRadiusFactor" command="SetSearchRadiusFactor" number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="1" max="100"/>
        <Documentation>Host points searched within this multiple of the patch's radius.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoverageRadius" command="SetCoverageRadius" number_of_elements="1" default_values="2.5">
        <DoubleRangeDomain name="range" min="1" max="100"/>
        <Documentation>Patch spacings around a host point the coverage test looks at.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoverageGap" command="SetCoverageGap" number_of_elements="1" default_values="135">
        <DoubleRangeDomain name="range" min="10" max="359"/>
        <Documentation>Widest angular gap (degrees) that still counts as covered.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoverageAngle" command="SetCoverageAngle" number_of_elements="1" default_values="60">
        <DoubleRangeDomain name="range" min="1" max="180"/>
        <Documentation>Largest angle (degrees) between a covered host point's base normal and the plane's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DomainMargin" command="SetDomainMargin" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>How far (in spans) a foot point may leave the host's domain.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="DetailResample" class="vtkDetailResample" label="Detail Resample">
      <Documentation short_help="Fill the holes a stretching edit opens; thin where it piles samples up.">
        Resamples a detailed patch after an edit of its base surface, in the parameter domain and
        only where the surface changed: stretched edges get new samples (their detail and arrays
        interpolated), piled-up points are thinned. InputIds and Inserted keep the original
        points' identity, so the edit can be undone exactly.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The patch with UV and Detail.</Documentation>
      </InputProperty>
      <InputProperty name="OriginalLattice" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The lattice before the edit.</Documentation>
      </InputProperty>
      <InputProperty name="DeformedLattice" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The lattice after the edit.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="InsertionRatio" command="SetInsertionRatio" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.5" max="100"/>
        <Documentation>Split edges longer than this times the original local edge length.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ThinningRatio" command="SetThinningRatio" number_of_elements="1" default_values="0.6">
        <DoubleRangeDomain name="range" min="0" max="0.95"/>
        <Documentation>Thin points closer than this times their original spacing (0: keep all).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumPasses" command="SetMaximumPasses" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="32"/>
        <Documentation>Refinement passes.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="GeometricDetailTransfer" class="vtkGeometricDetailTransfer"
                 label="Geometric Detail Transfer">
      <Documentation short_help="Transfer the detail of a source patch onto a target patch.">
        Both patches parameterized onto the unit square; base surfaces of NumberOfLevels levels;
        every source point's detail placed on the target's base at the same (u, v), scaled by
        DetailScale (0: the ratio of the base surfaces' sizes). Optional feature pairs warp where
        the detail lands; an optional C1 belt blends it into the target's own detail.
      </Documentation>
      <OutputPort name="Transferred" index="0"/>
      <OutputPort name="Target Base Lattice" index="1"/>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The source patch with UV.</Documentation>
      </InputProperty>
      <InputProperty name="Target" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The target patch with UV.</Documentation>
      </InputProperty>
      <InputProperty name="SourceFeatures" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Feature points on the source, paired in order with TargetFeatures.</Documentation>
      </InputProperty>
      <InputProperty name="TargetFeatures" port_index="3" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Their partners on the target.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfLevels" command="SetNumberOfLevels" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="12"/>
        <Documentation>Levels of both base surfaces: the detail finer than them moves.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InitialLatticeSize" command="SetInitialLatticeSize" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Spans of the coarsest level.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Smoothing" command="SetSmoothing" number_of_elements="1" default_values="0.02" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smoothing of both base surfaces (see the base surface's Smoothing): a bump narrower than a span moves with nearly its full height instead of leaving its local mean in the source's base.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DetailScale" command="SetDetailScale" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>w; 0 = sqrt(area of the target's base / area of the source's).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FeatureTolerance" command="SetFeatureTolerance" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>How far (a fraction of the patch's diagonal) a feature point may lie from its patch.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseBelt" command="SetUseBelt" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Blend into the target's own detail across a C1 belt.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RegionShape" command="SetRegionShape" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Rectangle"/>
          <Entry value="1" text="Disk"/>
        </EnumerationDomain>
        <Documentation>Shape of the effective and filter regions.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EffectiveRegion" command="SetEffectiveRegion" number_of_elements="4" default_values="0.3 0.7 0.3 0.7">
        <Documentation>Rectangle where F = 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FilterRegion" command="SetFilterRegion" number_of_elements="4" default_values="0.1 0.9 0.1 0.9">
        <Documentation>Rectangle outside which F = 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="2" default_values="0.5 0.5">
        <Documentation>Centre of the disks.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EffectiveRadius" command="SetEffectiveRadius" number_of_elements="1" default_values="0.2">
        <Documentation>Radius where F = 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FilterRadius" command="SetFilterRadius" number_of_elements="1" default_values="0.4">
        <Documentation>Radius outside which F = 0.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>

    <SourceProxy name="GeometricDetailMix" class="vtkGeometricDetailMix" label="Geometric Detail Mix">
      <Documentation short_help="Place a weighted combination of two sources' details on one target.">
        All three patches parameterized onto the unit square; the target keeps its sampling and
        shape, its detail replaced by Weight w1 D1 + (1 - Weight) w2 D2.
      </Documentation>
      <OutputPort name="Mixed" index="0"/>
      <OutputPort name="Target Base Lattice" index="1"/>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The target patch with UV.</Documentation>
      </InputProperty>
      <InputProperty name="FirstSource" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The first source patch with UV.</Documentation>
      </InputProperty>
      <InputProperty name="SecondSource" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The second source patch with UV.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfLevels" command="SetNumberOfLevels" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="12"/>
        <Documentation>Levels of the base surfaces.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InitialLatticeSize" command="SetInitialLatticeSize" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Spans of the coarsest level.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Smoothing" command="SetSmoothing" number_of_elements="1" default_values="0.02" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smoothing of the three base surfaces (see the base surface's Smoothing): a bump narrower than a span moves with nearly its full height instead of leaving its local mean in its source's base.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Weight" command="SetWeight" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The share of the first source's detail.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FirstDetailScale" command="SetFirstDetailScale" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>w1; 0 = from the base surfaces' sizes.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SecondDetailScale" command="SetSecondDetailScale" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>w2; 0 = from the base surfaces' sizes.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="PointDetail"/></Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">

    <WriterProxy name="ScanWriter" class="vtkScanWriter" label="PointDetail Scan Writer">
      <Documentation short_help="Write a point cloud as LAS, E57, PCD, PTS, PTX, XYZ/TXT or CSV.">
        Writes the points and every named point array in the format of the file's extension. A
        cloud read by the Scan Reader is written back alike: a LAS keeps its version, point
        format, scale, offset and variable-length records, and a point whose arrays did not
        change keeps its record byte for byte.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="LASPointFormat" command="SetLASPointFormat" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="10"/>
        <Documentation>LAS: the point data record format; -1: the one read, else 0 to 3 from the arrays.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LASResolution" command="SetLASResolution" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>LAS: the coordinates' resolution; 0: the one read, else 1e-7 of the extent.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PCDEncoding" command="SetPCDEncoding" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="ascii"/>
          <Entry value="1" text="binary"/>
          <Entry value="2" text="binary_compressed"/>
        </EnumerationDomain>
        <Documentation>PCD: how the points are stored.</Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="las e57 pcd pts ptx xyz txt asc csv" file_description="Point cloud scans (PointDetail)"/>
      </Hints>
    </WriterProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
