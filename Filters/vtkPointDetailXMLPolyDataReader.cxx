#include "vtkPointDetailXMLPolyDataReader.h"

#include "vtkPointDetailData.h"
#include "vtkPointDetailXMLDataParser.h"

#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkPointDetailXMLPolyDataReader);

namespace
{
// zlib's deflate, the best compression a VTK XML file can have, shrinks data at most this much
constexpr double BestCompression = 1032.0;

double Attribute(vtkXMLDataElement* element, const char* name, double fallback)
{
  const char* text = element->GetAttribute(name);
  return text ? std::strtod(text, nullptr) : fallback;
}

// The first count `element` or an element in it declares that is negative, or more values than
// `capacity` (the bytes a file could hold, uncompressed), as a message; empty when none.
std::string DeclaredTooMuch(vtkXMLDataElement* element, double capacity)
{
  // (the values each unit of a count stands for: a point's three coordinates, a cell's offset)
  const std::pair<const char*, double> counts[] = { { "NumberOfPoints", 3.0 },
    { "NumberOfVerts", 1.0 }, { "NumberOfLines", 1.0 }, { "NumberOfStrips", 1.0 },
    { "NumberOfPolys", 1.0 }, { "NumberOfCells", 1.0 },
    { "NumberOfTuples", Attribute(element, "NumberOfComponents", 1.0) } };
  for (const auto& [name, values] : counts)
  {
    const double count = Attribute(element, name, 0.0);
    if (count < 0.0 || count * values > capacity)
    {
      std::ostringstream message;
      message << "the file's header declares " << name << "=\"" << element->GetAttribute(name)
              << "\" in <" << element->GetName() << ">, "
              << (count < 0.0 ? "a negative count" : "more than a file of its size can hold")
              << ": the file is damaged";
      return message.str();
    }
  }
  for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
  {
    const std::string message = DeclaredTooMuch(element->GetNestedElement(i), capacity);
    if (!message.empty())
    {
      return message;
    }
  }
  return {};
}
} // namespace

int vtkPointDetailXMLPolyDataReader::ReadPrimaryElement(vtkXMLDataElement* ePrimary)
{
  double bytes = static_cast<double>(this->InputString.size());
  if (!this->ReadFromInputString && this->FileName)
  {
    std::error_code failed;
    const auto size = std::filesystem::file_size(this->FileName, failed);
    bytes = failed ? 0.0 : static_cast<double>(size);
  }
  vtkXMLDataElement* root = ePrimary->GetParent();
  const bool compressed = root && root->GetAttribute("compressor");
  const std::string tooMuch =
    DeclaredTooMuch(ePrimary, bytes * (compressed ? BestCompression : 1.0));
  if (!tooMuch.empty())
  {
    vtkErrorMacro(<< tooMuch);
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
