// PointDetail filters, private: what a filter needs when its input is split over the processes
// of a vtkMultiProcessController (pvbatch or pvserver under MPI). The stages are made of sums
// over the points, so each process sums its own piece and the controller adds them up.
#pragma once

#include "ProcessGroup.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkMultiProcessController;
class vtkPolyData;

namespace vtkPointDetailParallel
{
/// More than one process takes part.
bool IsDistributed(vtkMultiProcessController* controller);

/// A small input that every process needs whole (a lattice, a stroke, handles, feature points):
/// where a process has none (a source or reader that gives piece 0 only), the first process's
/// that has points. Collective.
vtkSmartPointer<vtkPolyData> Shared(vtkMultiProcessController* controller, vtkPolyData* local);

/// Whether this process's piece is empty while others have points: the filter then outputs an
/// empty piece. Collective when distributed; false when not (an empty input is an error).
bool EmptyPiece(vtkMultiProcessController* controller, vtkPolyData* local);

/// Every process's piece, appended in rank order, on every process; a point a piece holds as a
/// copy of another's (see CopiedPoints) is left out and its cells use the owner's point (the
/// same OriginalIds, or global ids). Collective.
vtkSmartPointer<vtkPolyData> Gathered(vtkMultiProcessController* controller, vtkPolyData* local);

/// Per point, whether it is a copy of a point another process owns: VTK's ghost array with the
/// DUPLICATEPOINT bit, as the selection marks the points its pieces share along the cells of a
/// mesh split over processes. All zero without that array. The sums and gathers skip copies;
/// what is computed point by point is computed for them too, alike.
std::vector<char> CopiedPoints(vtkPolyData* points);

/// Marks `copied` in the point ghost array of `points` (created when missing).
void MarkCopiedPoints(vtkPolyData* points, const std::vector<char>& copied);

/// Whether every process is `ok` (collective: all processes must call it, which is also what
/// keeps a process that failed from leaving the others waiting in a later sum).
bool AllAgree(vtkMultiProcessController* controller, bool ok);

class ControllerGroup;

/// Whether the pieces, `total` points over the processes, hold every point a reader recorded
/// in the field data FilePointCount of any piece (pieces of a mesh share points, so more is
/// fine); false with a message naming both counts when a piece was lost. Collective.
bool PiecesHoldTheFile(
  const ControllerGroup& group, vtkPolyData* local, double total, std::string& error);

/// The processes of a controller as the core sees them.
class ControllerGroup : public pointdetail::ProcessGroup
{
public:
  explicit ControllerGroup(vtkMultiProcessController* controller)
    : Controller(controller)
  {
  }
  int Size() const override;
  int Rank() const override;
  void Sum(std::vector<double>& values) const override;
  void Minimum(std::vector<double>& values) const override;
  std::vector<double> Gather(const std::vector<double>& values) const override;
  std::vector<std::int64_t> Gather(const std::vector<std::int64_t>& values) const override;
  using pointdetail::ProcessGroup::Sum;

private:
  vtkMultiProcessController* Controller;
};
} // namespace vtkPointDetailParallel
