/**
 * @namespace vtkPointDetailXMLFileCheck
 * @brief   checks of a VTK XML file's header against the file, before VTK's reader trusts it
 *
 * vtkXMLReader allocates what a file declares before it reads a byte of data: a count in the
 * header (NumberOfPoints="36000000000") or the uncompressed size of a compressed block (the
 * block header's words) becomes an allocation of that size, and a 4 KB file makes the process
 * abort or take all the machine's memory. These checks bound every such number by what a file
 * of its size can hold. vtkPointDetailXMLPolyDataReader runs them.
 *
 * @sa vtkPointDetailXMLPolyDataReader
 */
#ifndef vtkPointDetailXMLFileCheck_h
#define vtkPointDetailXMLFileCheck_h

#include <vtkType.h>

#include <istream>
#include <string>

class vtkXMLDataElement;

namespace vtkPointDetailXMLFileCheck
{
/// How much `compressor` (the file's attribute: vtkZLibDataCompressor, vtkLZ4DataCompressor,
/// vtkLZMADataCompressor; null when uncompressed) shrinks data at most.
double MostCompression(const char* compressor);

/// The first count `primary` (the file's <PolyData>) or an element in it declares that is
/// negative or stands for more values than a file of `bytes` could hold (compressed by
/// `compressor`), or an array of an unknown type or without components, as a message; empty
/// when there is none.
std::string DeclaredCounts(vtkXMLDataElement* primary, double bytes, const char* compressor);

/// The first compressed array (format "binary" or "appended", of the file whose root element is
/// `root`, read from `file` of `bytes`) whose block header is damaged, as a message: a header or
/// blocks beyond the file's end, or a block larger than its stored size could give. Empty when
/// all are sound, or the file is not compressed. `appendedPosition` is where the appended data
/// begins (vtkXMLDataParser::GetAppendedDataPosition), negative without appended data.
std::string CompressedBlocks(
  std::istream& file, double bytes, vtkXMLDataElement* root, vtkTypeInt64 appendedPosition);
} // namespace vtkPointDetailXMLFileCheck

#endif
