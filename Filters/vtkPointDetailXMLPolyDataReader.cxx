#include "vtkPointDetailXMLPolyDataReader.h"

#include "vtkPointDetailData.h"
#include "vtkPointDetailXMLDataParser.h"

#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPointDetailXMLPolyDataReader);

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
