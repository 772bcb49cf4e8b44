/**
 * @class   vtkPointDetailXMLPPolyDataReader
 * @brief   reads parallel VTK XML polydata (.pvtp) in every data mode, on any expat
 *
 * vtkXMLPPolyDataReader whose summary file and pieces are read with
 * vtkPointDetailXMLDataParser (the pieces by vtkPointDetailXMLPolyDataReader), so that pieces
 * written in appended mode read on an expat that defers reparsing; see
 * vtkPointDetailXMLDataParser. Everything else is vtkXMLPPolyDataReader's: each process that
 * asks for a piece gets its share of the files.
 *
 * Unlike vtkPointDetailXMLPolyDataReader it records no `FilePointCount`: a process reads only
 * its own pieces' files and cannot tell the total.
 *
 * @sa vtkPointDetailXMLPolyDataReader vtkPointDetailXMLDataParser
 */
#ifndef vtkPointDetailXMLPPolyDataReader_h
#define vtkPointDetailXMLPPolyDataReader_h

#include "PointDetailFiltersModule.h"

#include <vtkXMLPPolyDataReader.h>

class POINTDETAILFILTERS_EXPORT vtkPointDetailXMLPPolyDataReader : public vtkXMLPPolyDataReader
{
public:
  static vtkPointDetailXMLPPolyDataReader* New();
  vtkTypeMacro(vtkPointDetailXMLPPolyDataReader, vtkXMLPPolyDataReader);

protected:
  vtkPointDetailXMLPPolyDataReader() = default;
  ~vtkPointDetailXMLPPolyDataReader() override = default;

  void CreateXMLParser() override;
  vtkXMLDataReader* CreatePieceReader() override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkPointDetailXMLPPolyDataReader(const vtkPointDetailXMLPPolyDataReader&) = delete;
  void operator=(const vtkPointDetailXMLPPolyDataReader&) = delete;
};

#endif
