#include "vtkPointDetailXMLPPolyDataReader.h"

#include "vtkPointDetailData.h"
#include "vtkPointDetailXMLDataParser.h"
#include "vtkPointDetailXMLPolyDataReader.h"

#include <vtkFieldData.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPointDetailXMLPPolyDataReader);

void vtkPointDetailXMLPPolyDataReader::CreateXMLParser()
{
  if (this->XMLParser)
  {
    this->DestroyXMLParser();
  }
  this->XMLParser = vtkPointDetailXMLDataParser::New();
}

vtkXMLDataReader* vtkPointDetailXMLPPolyDataReader::CreatePieceReader()
{
  return vtkPointDetailXMLPolyDataReader::New();
}

int vtkPointDetailXMLPPolyDataReader::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const int read = this->Superclass::RequestData(request, inputVector, outputVector);
  // a piece file's count is not the whole's: the check must not see it
  if (vtkPolyData* output = vtkPolyData::GetData(outputVector, 0))
  {
    output->GetFieldData()->RemoveArray(vtkPointDetailArrays::FilePointCountName());
  }
  return read && !this->ReadError;
}
