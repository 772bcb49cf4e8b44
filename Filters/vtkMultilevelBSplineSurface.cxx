#include "vtkMultilevelBSplineSurface.h"

#include "MultilevelBSplineFit.h"
#include "Parallel.h"
#include "vtkPointDetailData.h"
#include "vtkPointDetailParallel.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <limits>

vtkStandardNewMacro(vtkMultilevelBSplineSurface);

vtkMultilevelBSplineSurface::vtkMultilevelBSplineSurface()
{
  this->SetNumberOfOutputPorts(2);
  this->SetUVArrayName(vtkPointDetailArrays::UVName());
}

vtkMultilevelBSplineSurface::~vtkMultilevelBSplineSurface()
{
  this->SetUVArrayName(nullptr);
}

int vtkMultilevelBSplineSurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

namespace
{
// The bounds (umin, umax, vmin, vmax) of the parameters on all processes; false when they span
// no area.
bool ParameterRange(vtkMultiProcessController* controller, const pointdetail::Points2& uv,
  std::array<double, 4>& bounds)
{
  // as smallest values: umin, -umax, vmin, -vmax
  const double huge = std::numeric_limits<double>::max();
  double b[4] = { huge, huge, huge, huge };
  for (const auto& p : uv)
  {
    b[0] = std::min(b[0], p.x());
    b[1] = std::min(b[1], -p.x());
    b[2] = std::min(b[2], p.y());
    b[3] = std::min(b[3], -p.y());
  }
  std::vector<double> smallest(b, b + 4);
  vtkPointDetailParallel::ControllerGroup(controller).Minimum(smallest);
  bounds = { smallest[0], -smallest[1], smallest[2], -smallest[3] };
  return bounds[1] > bounds[0] && bounds[3] > bounds[2];
}

// The points fitted (`subset`; empty: all of them): this process's own, not its copies of
// other processes' points, and with `simplifiedOnly` only those marked in Simplified;
// `noneHere` when this process fits none. False when the subset is asked for and no process
// marks a point.
bool FittedPoints(vtkPolyData* input, const std::vector<char>& copied, bool simplifiedOnly,
  vtkMultiProcessController* controller, pointdetail::IndexList& subset, bool& noneHere)
{
  const bool copies = std::find(copied.begin(), copied.end(), 1) != copied.end();
  if (!simplifiedOnly)
  {
    for (std::size_t i = 0; copies && i < copied.size(); ++i)
    {
      if (!copied[i])
      {
        subset.push_back(static_cast<pointdetail::Index>(i));
      }
    }
    noneHere = copies && subset.empty();
    return true;
  }
  vtkDataArray* mask = input->GetPointData()->GetArray(vtkPointDetailArrays::SimplifiedName());
  for (vtkIdType i = 0; mask && i < mask->GetNumberOfTuples(); ++i)
  {
    if (mask->GetComponent(i, 0) != 0 && !(copies && copied[static_cast<std::size_t>(i)]))
    {
      subset.push_back(i);
    }
  }
  noneHere = mask && subset.empty();
  // over all processes (an empty piece has no mask; every process sums)
  std::vector<double> marked{ static_cast<double>(subset.size()), mask ? 1.0 : 0.0 };
  vtkPointDetailParallel::ControllerGroup(controller).Sum(marked);
  return !(marked[1] > 0.0 && marked[0] == 0.0);
}
} // namespace

int vtkMultilevelBSplineSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* lattice = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 1);

  using namespace vtkPointDetailData;
  vtkMultiProcessController* controller = this->Controller;
  const bool distributed = vtkPointDetailParallel::IsDistributed(controller);
  std::string error;
  pointdetail::Points3 points;
  pointdetail::Points2 uv;
  // a process's piece may be empty when the input is split
  const bool emptyPiece = distributed && input->GetNumberOfPoints() == 0;
  const bool read = emptyPiece ||
    (ReadPoints(input, points, error) &&
      ReadVectors(input->GetPointData(), this->UVArrayName, input->GetNumberOfPoints(), uv, error));
  if (!vtkPointDetailParallel::AllAgree(controller, read))
  {
    vtkErrorMacro(<< (read ? std::string("another process could not read its piece") : error));
    return 0;
  }

  // the copies of points another process owns are fitted there, not twice
  const std::vector<char> copied =
    vtkPointDetailParallel::CopiedPoints(distributed ? input : nullptr);
  pointdetail::IndexList subset;
  bool noneMarkedHere = false; // (an empty subset would mean all the points)
  if (!FittedPoints(input, copied, this->FitOnSimplifiedSubset, controller, subset, noneMarkedHere))
  {
    vtkErrorMacro(<< "FitOnSimplifiedSubset is on but no point is marked in \""
                  << vtkPointDetailArrays::SimplifiedName() << "\"");
    return 0;
  }

  pointdetail::MultilevelFitOptions options;
  options.NumberOfLevels = this->NumberOfLevels;
  options.Method = static_cast<pointdetail::LevelFit>(this->FitMethod);
  options.Smoothing = this->Smoothing;
  options.InitialSpansU = this->InitialLatticeSize[0];
  options.InitialSpansV = this->InitialLatticeSize[1];
  const vtkPointDetailParallel::ControllerGroup processes(controller);
  options.Processes = &processes;
  if (this->AutomaticBounds)
  {
    if (!ParameterRange(controller, uv, options.Bounds))
    {
      vtkErrorMacro(<< "the parameters \"" << this->UVArrayName
                    << "\" span no area (all points have the same u or the same v)");
      return 0;
    }
  }
  else
  {
    std::copy(this->ParameterBounds, this->ParameterBounds + 4, options.Bounds.begin());
  }

  pointdetail::MultilevelFitResult fit;
  pointdetail::Points3 base;
  pointdetail::Points3 normals(points.size());
  const bool computed = CallCore(this, [&] {
    fit = noneMarkedHere
      ? pointdetail::FitMultilevelBSpline({}, {}, {}, options, MakeProgress(this, 0.0, 0.9))
      : pointdetail::FitMultilevelBSpline(
          uv, points, subset, options, MakeProgress(this, 0.0, 0.9));
    base.resize(points.size());
    pointdetail::ParallelFor(0, points.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        const pointdetail::SurfaceSample sample = fit.Lattice.Sample(uv[i].x(), uv[i].y());
        base[i] = sample.Position;
        normals[i] = sample.Normal();
      }
    });
  });
  if (!computed)
  {
    return 0;
  }

  WriteLattice(fit.Lattice, lattice);
  vtkNew<vtkDoubleArray> residuals;
  residuals->SetName(vtkPointDetailArrays::LevelResidualsName());
  for (double r : fit.LevelResiduals)
  {
    residuals->InsertNextValue(r);
  }
  lattice->GetFieldData()->AddArray(residuals);

  surface->ShallowCopy(input);
  WritePoints(surface, base);
  vtkSmartPointer<vtkDataArray> normalArray =
    MakeFloatArray(vtkPointDetailArrays::NormalsName(), normals);
  surface->GetPointData()->SetNormals(normalArray);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMultilevelBSplineSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << "\n";
  os << indent << "FitMethod: " << this->FitMethod << "\n";
  os << indent << "Smoothing: " << this->Smoothing << "\n";
  os << indent << "InitialLatticeSize: " << this->InitialLatticeSize[0] << " "
     << this->InitialLatticeSize[1] << "\n";
  os << indent << "FitOnSimplifiedSubset: " << this->FitOnSimplifiedSubset << "\n";
  os << indent << "AutomaticBounds: " << this->AutomaticBounds << "\n";
  os << indent << "ParameterBounds: " << this->ParameterBounds[0] << " " << this->ParameterBounds[1]
     << " " << this->ParameterBounds[2] << " " << this->ParameterBounds[3] << "\n";
  os << indent << "UVArrayName: " << (this->UVArrayName ? this->UVArrayName : "(none)") << "\n";
}
