/**
 * @class   vtkPointSetRedistribution
 * @brief   shares a point cloud or mesh out over the processes, in slabs, by messages of its own
 *
 * ParaView's RedistributeDataSet ships pieces between processes as VTK XML: on an expat that
 * defers reparsing (expat 2.6, Debian 12's 2.5.0-1+deb12u5) the processes that receive them
 * fail to parse them and go on with nothing, and it drops a point cloud without cells. This
 * filter sends the pieces through the controller in VTK's legacy binary form, which no XML
 * parser reads, and keeps points without cells.
 *
 * Each process gets a slab of the points along the longest axis of their bounding box, the
 * slabs holding about equal counts (cut at a histogram of the coordinates summed over the
 * processes). A point's slab follows from its position alone: the pieces do not depend on the
 * order of the points or on how the input was split (typically a reader that gives the whole
 * file to the first process).
 *
 * Input: a vtkPolyData, any piece of it on each process (possibly empty).
 * Output: this process's slab, its points with all their point data. A cell (vertex, line,
 * polygon, strip) goes whole with its first point, with its cell data, so its other points may
 * be on two processes, under one global id (as RedistributeDataSet splits a mesh; the
 * PointDetail filters count such a point once). The global ids number the points: the input's
 * own when every piece has them, else a new point array `GlobalIds` (vtkIdTypeArray) with the
 * points' order in the pieces taken in rank order. A point that comes to a process twice under
 * one global id is kept once. The field data is the first non-empty piece's.
 *
 * Fails with a message when no process has points, or when the input records in field data
 * `FilePointCount` (vtkPointDetailXMLPolyDataReader does) more points than its pieces hold: a
 * process lost its piece. With a single process the output is the input.
 *
 * @sa vtkPointPatchSelection vtkPointDetailXMLPolyDataReader
 */
#ifndef vtkPointSetRedistribution_h
#define vtkPointSetRedistribution_h

#include "PointDetailFiltersModule.h"
#include "vtkPointDetailAlgorithm.h"

class POINTDETAILFILTERS_EXPORT vtkPointSetRedistribution : public vtkPointDetailAlgorithm
{
public:
  static vtkPointSetRedistribution* New();
  vtkTypeMacro(vtkPointSetRedistribution, vtkPointDetailAlgorithm);

protected:
  vtkPointSetRedistribution() = default;
  ~vtkPointSetRedistribution() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPointSetRedistribution(const vtkPointSetRedistribution&) = delete;
  void operator=(const vtkPointSetRedistribution&) = delete;
};

#endif
