#include "vtkPointDetailXMLPPolyDataReader.h"

#include "vtkPointDetailData.h"
#include "vtkPointDetailXMLDataParser.h"
#include "vtkPointDetailXMLPolyDataReader.h"

#include <vtkAbstractArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <sstream>
#include <string>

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

int vtkPointDetailXMLPPolyDataReader::CanReadPiece(int index)
{
  const int readable = this->Superclass::CanReadPiece(index);
  if (!readable && this->UnreadPiece < 0)
  {
    this->UnreadPiece = index;
  }
  return readable;
}

bool vtkPointDetailXMLPPolyDataReader::CopyFits(
  vtkAbstractArray* inArray, vtkAbstractArray* outArray, vtkIdType tuples, vtkIdType start)
{
  if (!inArray || !outArray)
  {
    return true; // (VTK skips a missing array)
  }
  const bool alike = inArray->GetDataType() == outArray->GetDataType() &&
    inArray->GetNumberOfComponents() == outArray->GetNumberOfComponents();
  if (alike && inArray->GetNumberOfTuples() >= tuples &&
    outArray->GetNumberOfTuples() >= start + tuples)
  {
    return true;
  }
  std::ostringstream unlike;
  if (alike)
  {
    unlike << inArray->GetNumberOfTuples() << " tuples, not the " << tuples
           << " the pieces declare";
  }
  else
  {
    unlike << inArray->GetNumberOfComponents() << " components of "
           << inArray->GetDataTypeAsString() << ", the summary file declares "
           << outArray->GetNumberOfComponents() << " of " << outArray->GetDataTypeAsString();
  }
  vtkErrorMacro(<< "piece " << this->Piece << " of " << this->FileName << ": its array '"
                << (inArray->GetName() ? inArray->GetName() : "") << "' has " << unlike.str());
  if (this->UnreadPiece < 0)
  {
    this->UnreadPiece = this->Piece;
  }
  return false;
}

void vtkPointDetailXMLPPolyDataReader::CopyArrayForPoints(
  vtkAbstractArray* inArray, vtkAbstractArray* outArray)
{
  const vtkIdType tuples = this->GetNumberOfPointsInPiece(this->Piece);
  if (this->CopyFits(inArray, outArray, tuples, this->StartPoint))
  {
    this->Superclass::CopyArrayForPoints(inArray, outArray);
  }
}

void vtkPointDetailXMLPPolyDataReader::CopyArrayForCells(
  vtkAbstractArray* inArray, vtkAbstractArray* outArray)
{
  if (this->CopyFits(inArray, outArray, this->GetNumberOfCellsInPiece(this->Piece), 0))
  {
    this->Superclass::CopyArrayForCells(inArray, outArray);
  }
}

int vtkPointDetailXMLPPolyDataReader::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // a summary file this process alone cannot read (see the class comment): its output marked
  this->InformationFailed =
    !this->Superclass::RequestInformation(request, inputVector, outputVector);
  return 1;
}

int vtkPointDetailXMLPPolyDataReader::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->UnreadPiece = -1;
  const int read =
    this->InformationFailed ? 0 : this->Superclass::RequestData(request, inputVector, outputVector);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (output && (this->UnreadPiece >= 0 || this->DataError || this->InformationFailed))
  {
    // (a piece whose file is missing cannot be read; one whose data is broken sets DataError,
    // and the piece being read is the broken one)
    if (this->UnreadPiece < 0)
    {
      this->UnreadPiece = this->InformationFailed ? -1 : this->Piece;
    }
    const std::string what = this->InformationFailed
      ? std::string("the summary file ")
      : "piece " + std::to_string(this->UnreadPiece) + " of ";
    vtkErrorMacro(<< "cannot read " << what << this->FileName
                  << " (see the error above): this process's output is empty");
    output->Initialize();
    vtkNew<vtkIntArray> mark;
    mark->SetName(vtkPointDetailArrays::PieceNotReadName());
    mark->InsertNextValue(this->UnreadPiece);
    output->GetFieldData()->AddArray(mark);
    return 1; // (see the class comment)
  }
  // a piece file's count is not the whole's: the check must not see it
  if (output)
  {
    output->GetFieldData()->RemoveArray(vtkPointDetailArrays::FilePointCountName());
  }
  return read && !this->ReadError;
}
