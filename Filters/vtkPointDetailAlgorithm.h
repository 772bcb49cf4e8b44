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
 * @sa vtkMultiProcessController
 */
#ifndef vtkPointDetailAlgorithm_h
#define vtkPointDetailAlgorithm_h

#include "PointDetailFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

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

protected:
  vtkPointDetailAlgorithm();
  ~vtkPointDetailAlgorithm() override;

  /// The controller when more than one process takes part, else null.
  vtkMultiProcessController* DistributedController() const;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkPointDetailAlgorithm(const vtkPointDetailAlgorithm&) = delete;
  void operator=(const vtkPointDetailAlgorithm&) = delete;
};

#endif
