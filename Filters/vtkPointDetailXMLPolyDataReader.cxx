#include "vtkPointDetailXMLPolyDataReader.h"

#include "vtkPointDetailData.h"
#include "vtkPointDetailXMLDataParser.h"
#include "vtkPointDetailXMLFileCheck.h"

#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <filesystem>
#include <fstream>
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
