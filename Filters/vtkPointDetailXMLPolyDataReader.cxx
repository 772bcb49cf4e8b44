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
  std::istream* bytesOf = &text;
  double bytes = 0.0;
  if (this->ReadFromInputString)
  {
    text.str(this->InputString);
    bytes = static_cast<double>(this->InputString.size());
  }
  else if (this->FileName)
  {
    std::error_code failed;
    const auto size = std::filesystem::file_size(this->FileName, failed);
    bytes = failed ? 0.0 : static_cast<double>(size);
    file.open(this->FileName, std::ios::binary);
    bytesOf = &file;
  }
  vtkXMLDataElement* root = ePrimary->GetParent();
  const bool compressed = root && root->GetAttribute("compressor");
  std::string damaged = vtkPointDetailXMLFileCheck::DeclaredCounts(ePrimary, bytes, compressed);
  if (damaged.empty())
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
