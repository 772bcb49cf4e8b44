#include "vtkPointDetailXMLPolyDataReader.h"

#include "vtkPointDetailData.h"
#include "vtkPointDetailXMLDataParser.h"
#include "vtkPointDetailXMLFileCheck.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkPointDetailXMLPolyDataReader);

int vtkPointDetailXMLPolyDataReader::ReadPrimaryElement(vtkXMLDataElement* ePrimary)
{
  std::istringstream text;
  std::ifstream file;
  std::istream* bytesOf = nullptr; // (none for a stream of unknown size: VTK's SetStream)
  double bytes = 0.0;
  std::error_code failed;
  if (this->ReadFromInputString)
  {
    text.str(this->InputString);
    bytes = static_cast<double>(this->InputString.size());
    bytesOf = &text;
  }
  else if (this->FileName && std::filesystem::is_regular_file(this->FileName, failed))
  {
    bytes = static_cast<double>(std::filesystem::file_size(this->FileName, failed));
    file.open(this->FileName, std::ios::binary);
    bytesOf = failed ? nullptr : &file;
  }
  vtkXMLDataElement* root = ePrimary->GetParent();
  const char* compressor = root ? root->GetAttribute("compressor") : nullptr;
  this->ValueCapacity = bytesOf ? bytes * vtkPointDetailXMLFileCheck::MostCompression(compressor)
                                : std::numeric_limits<double>::infinity();
  std::string damaged;
  if (bytesOf)
  {
    damaged = vtkPointDetailXMLFileCheck::DeclaredCounts(ePrimary, bytes, compressor);
  }
  if (bytesOf && damaged.empty())
  {
    damaged = vtkPointDetailXMLFileCheck::CompressedBlocks(
      *bytesOf, bytes, root, this->XMLParser->GetAppendedDataPosition());
  }
  if (!damaged.empty())
  {
    vtkErrorMacro(<< damaged);
    return 0;
  }
  return this->Superclass::ReadPrimaryElement(ePrimary);
}

int vtkPointDetailXMLPolyDataReader::OpenStream()
{
  // a FIFO or a device (a piece file a summary names: /dev/stdin) would be read forever
  std::error_code failed;
  if (!this->ReadFromInputString && !this->Stream && this->FileName &&
    std::filesystem::exists(this->FileName, failed) &&
    !std::filesystem::is_regular_file(this->FileName, failed))
  {
    vtkErrorMacro(<< this->FileName << " is not a regular file");
    return 0;
  }
  return this->Superclass::OpenStream();
}

int vtkPointDetailXMLPolyDataReader::ReadArrayValues(vtkXMLDataElement* da, vtkIdType arrayIndex,
  vtkAbstractArray* array, vtkIdType startIndex, vtkIdType numValues, FieldType type)
{
  if (!this->Superclass::ReadArrayValues(da, arrayIndex, array, startIndex, numValues, type))
  {
    return 0;
  }
  // VTK sizes a cell array's connectivity by its last offset and takes the connectivity as
  // point numbers unchecked: a damaged value is an allocation of its size, or a read anywhere
  auto* values = vtkDataArray::SafeDownCast(array);
  vtkXMLDataElement* cells = da->GetParent();
  const char* name = da->GetAttribute("Name");
  const bool isCells = cells &&
    (std::strcmp(cells->GetName(), "Verts") == 0 || std::strcmp(cells->GetName(), "Lines") == 0 ||
      std::strcmp(cells->GetName(), "Strips") == 0 || std::strcmp(cells->GetName(), "Polys") == 0);
  if (!values || !name || !isCells || numValues <= 0)
  {
    return 1;
  }
  if (std::strcmp(name, "offsets") == 0)
  {
    double previous = 0.0;
    for (vtkIdType k = arrayIndex; k < arrayIndex + numValues; ++k)
    {
      const double offset = values->GetComponent(k, 0);
      if (!(offset >= previous) || offset > this->ValueCapacity)
      {
        vtkErrorMacro(<< "the offsets of the <" << cells->GetName() << "> are "
                      << (offset > this->ValueCapacity ? "more than a file of its size can hold"
                                                       : "not in order")
                      << ": the file is damaged");
        return 0;
      }
      previous = offset;
    }
  }
  else if (std::strcmp(name, "connectivity") == 0)
  {
    double range[2];
    values->GetRange(range, 0);
    const auto points = static_cast<double>(this->GetNumberOfPointsInPiece(this->Piece));
    if (range[0] < 0.0 || range[1] >= points)
    {
      vtkErrorMacro(<< "the <" << cells->GetName() << "> refer to point "
                    << (range[0] < 0.0 ? range[0] : range[1]) << " of "
                    << static_cast<long long>(points) << ": the file is damaged");
      return 0;
    }
  }
  return 1;
}

void vtkPointDetailXMLPolyDataReader::CreateXMLParser()
{
  if (this->XMLParser)
  {
    this->DestroyXMLParser();
  }
  this->XMLParser = vtkPointDetailXMLDataParser::New();
}

int vtkPointDetailXMLPolyDataReader::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  if (this->ReadError)
  {
    return 0; // the superclass has said why
  }
  vtkIdType total = 0;
  for (int piece = 0; piece < this->NumberOfPieces; ++piece)
  {
    total += this->GetNumberOfPointsInPiece(piece);
  }
  vtkPointDetailData::RecordFilePointCount(vtkPolyData::GetData(outputVector, 0), total);
  return 1;
}
