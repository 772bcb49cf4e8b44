# The VTK module PointDetail::Filters: one vtkPolyDataAlgorithm per stage, each a thin layer
# that reads arrays, calls the core (Filters/Core) and writes arrays, errors and progress.
set(classes
  vtkBaseSurfaceDirectFFD
  vtkBaseSurfaceSculpt
  vtkBaseSurfaceStretch
  vtkBaseSurfaceTwist
  vtkDetailBeltAlgorithm
  vtkDetailResample
  vtkGeometricDetailBlend
  vtkGeometricDetailExtraction
  vtkGeometricDetailMapping
  vtkGeometricDetailMix
  vtkGeometricDetailTransfer
  vtkMeshlessParameterization
  vtkMultilevelBSplineSurface
  vtkPatchPaste
  vtkPointDetailAlgorithm
  vtkPointPatchSelection)

vtk_module_add_module(PointDetail::Filters
  CLASSES ${classes}
  SOURCES vtkPointDetailData.cxx vtkPointDetailParallel.cxx
  PRIVATE_HEADERS vtkPointDetailData.h vtkPointDetailParallel.h)
vtk_module_link(PointDetail::Filters PRIVATE PointDetail::Core)
