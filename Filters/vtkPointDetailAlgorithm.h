/**
 * @class   vtkPointDetailAlgorithm
 * @brief   base of the PointDetail filters: the processes a point set is split over
 *
 * Every PointDetail filter runs unchanged on a point set split over the processes of a
 * vtkMultiProcessController (pvbatch or pvserver under MPI, one piece per rank) and gives the
 * serial result: the stages made of sums add them across processes, the small parts (a
 * boundary loop, a simplified subset, the region a patch can reach, a lattice, a stroke) are
 * gathered or shared, the rest is computed where the points are. An update is then collective:
 * every process must run it (a process's piece may be empty).
 *
 * Controller: by default the global controller; with none, or one process, everything is here.
 * Set it to null to run serially on data every process holds whole.
 *
 * An input marked `PieceNotRead` (a process's piece a parallel reader could not read, see
 * vtkPointDetailXMLPPolyDataReader) fails the update, on every process when split.
 *
 * @sa vtkMultiProcessController
 */
#ifndef vtkPointDetailAlgorithm_h
#define vtkPointDetailAlgorithm_h

#include "PointDetailFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <cstdint>
#include <vector>

class vtkMultiProcessController;

class POINTDETAILFILTERS_EXPORT vtkPointDetailAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkPointDetailAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The processes the input is split over (default: the global controller).
   */
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// Refuses, on every process together, an input a reader marked `PieceNotRead`; then
  /// vtkPolyDataAlgorithm's.
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

protected:
  vtkPointDetailAlgorithm();
  ~vtkPointDetailAlgorithm() override;

  /// The controller when more than one process takes part, else null.
  vtkMultiProcessController* DistributedController() const;

  /// How an output of RequestWhole is shared out again.
  enum OutputRows
  {
    EveryProcess = -1, ///< the same whole output on every process (a lattice)
    ByOwner = -2,      ///< each process its own points (the output carries its inputs' arrays), and
                       ///< the cells whose first point it owns, with copies of their other points
                       ///< (DUPLICATEPOINT in vtkGhostType)
    // k >= 0: row i of the output is row i of input port k: each process the rows of its points
    // of that input (its copies of others' too), with the input piece's cells
  };

  /// For filters that need their inputs whole (patches, pieces to paste: small next to the
  /// cloud): the inputs of the ports `gathered` are gathered from every process (copies of
  /// points another process owns left out), those of
  /// `shared` shared from the first that has them, RequestData runs on them as serially (the
  /// same on every process), and output port o is shared out as `outputs[o]` says. Call it
  /// from RequestData when DistributedController() is not null; it returns RequestData's.
  int RequestWhole(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector, const std::vector<int>& gathered,
    const std::vector<int>& shared, const std::vector<int>& outputs);
  /// True while RequestWhole runs RequestData on the whole inputs.
  bool Whole = false;
  /// After RequestWhole: per input port gathered, the row of the whole input where this
  /// process's points begin, and the row of each of its points (a copy of another process's:
  /// its owner's), for outputs that refer to input rows.
  std::vector<vtkIdType> WholeFirstRow;
  std::vector<std::vector<std::int64_t>> WholeRows;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkPointDetailAlgorithm(const vtkPointDetailAlgorithm&) = delete;
  void operator=(const vtkPointDetailAlgorithm&) = delete;
};

#endif
