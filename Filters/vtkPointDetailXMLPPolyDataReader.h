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
 * A piece that cannot be read (a missing or broken file, or arrays unlike the summary's), or a
 * summary file that this process cannot read, is an error, where VTK's reader leaves the piece
 * out and says nothing more: the output is then empty, with field data `PieceNotRead` (the
 * piece's number), and the update still succeeds, so that the PointDetail filters downstream
 * run on every process and fail there together (vtkPointDetailAlgorithm), instead of computing
 * without the piece, or waiting for a process whose pipeline stopped. The mark is field data:
 * a filter between the reader and the PointDetail filters must keep it (or fail itself).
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
  int CanReadPiece(int index) override;
  // VTK copies a piece's array into the whole's by the summary file's layout: an array whose
  // type or components differ from what the summary declares would be written past the end
  void CopyArrayForPoints(vtkAbstractArray* inArray, vtkAbstractArray* outArray) override;
  void CopyArrayForCells(vtkAbstractArray* inArray, vtkAbstractArray* outArray) override;
  vtkXMLDataReader* CreatePieceReader() override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  int UnreadPiece = -1; // the first of this process's pieces that could not be read
  bool InformationFailed = false;
  // whether `tuples` of `inArray` fit row `start` on of `outArray`, alike; else an error
  bool CopyFits(
    vtkAbstractArray* inArray, vtkAbstractArray* outArray, vtkIdType tuples, vtkIdType start);

  vtkPointDetailXMLPPolyDataReader(const vtkPointDetailXMLPPolyDataReader&) = delete;
  void operator=(const vtkPointDetailXMLPPolyDataReader&) = delete;
};

#endif
