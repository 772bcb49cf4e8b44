/**
 * @class   vtkPointDetailXMLPolyDataReader
 * @brief   reads VTK XML polydata (.vtp) in every data mode, on any expat
 *
 * vtkXMLPolyDataReader with vtkPointDetailXMLDataParser as its parser: files in appended mode
 * (base64 or raw, what vtkXMLPolyDataWriter and ParaView write by default) read on an expat
 * that defers reparsing (2.6, or Debian 12's 2.5.0-1+deb12u5), where VTK's own reader fails
 * with "not well-formed (invalid token)". Everything else is vtkXMLPolyDataReader's: FileName,
 * pieces (a file's pieces are shared out over the processes that ask for them), every array.
 *
 * Output field data `FilePointCount` (vtkIdTypeArray, one value): the number of points in all
 * the file's pieces, so that a pipeline split over processes can tell when the pieces it holds
 * do not add up to the file (vtkPointPatchSelection checks it).
 *
 * A header that declares more points, cells or values than a file of its size could hold (even
 * compressed at its compressor's best: zlib 1032:1), or a negative count, an array of a type
 * VTK does not know, or a compressed block larger than its stored size can give, is refused
 * with an error before anything is allocated (vtkPointDetailXMLFileCheck): VTK's own reader
 * allocates what a damaged header says (36 billion values abort the process; a 4 GB block
 * in a 4 KB file takes all the memory). A FIFO or a device is refused too (read forever).
 *
 * @sa vtkPointDetailXMLPPolyDataReader vtkPointDetailXMLDataParser
 */
#ifndef vtkPointDetailXMLPolyDataReader_h
#define vtkPointDetailXMLPolyDataReader_h

#include "PointDetailFiltersModule.h"

#include <vtkXMLPolyDataReader.h>

class POINTDETAILFILTERS_EXPORT vtkPointDetailXMLPolyDataReader : public vtkXMLPolyDataReader
{
public:
  static vtkPointDetailXMLPolyDataReader* New();
  vtkTypeMacro(vtkPointDetailXMLPolyDataReader, vtkXMLPolyDataReader);

protected:
  vtkPointDetailXMLPolyDataReader() = default;
  ~vtkPointDetailXMLPolyDataReader() override = default;

  void CreateXMLParser() override;
  int ReadPrimaryElement(vtkXMLDataElement* ePrimary) override;
  int OpenStream() override;
  int ReadArrayValues(vtkXMLDataElement* da, vtkIdType arrayIndex, vtkAbstractArray* array,
    vtkIdType startIndex, vtkIdType numValues, FieldType type = OTHER) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  double ValueCapacity = 0.0; // the values a file of its size can hold (infinite: unknown)

  vtkPointDetailXMLPolyDataReader(const vtkPointDetailXMLPolyDataReader&) = delete;
  void operator=(const vtkPointDetailXMLPolyDataReader&) = delete;
};

#endif
