#include "vtkScanReader.h"

#include "Error.h"
#include "ScanFile.h"
#include "vtkPointDetailData.h"
#include "vtkPointDetailXMLPolyDataReader.h"
#include "vtkScanTable.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>
#include <cctype>

vtkStandardNewMacro(vtkScanReader);

namespace
{
bool IsVtp(const std::string& path)
{
  if (path.size() < 4)
  {
    return false;
  }
  std::string extension = path.substr(path.size() - 4);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".vtp";
}

// Whether a piece after the first reads a part of `path` of its own (a header that cannot be
// read: every piece tries, and fails alike).
bool ReadsInPieces(const std::string& path)
{
  if (IsVtp(path))
  {
    return false;
  }
  try
  {
    return pointdetail::scan::ScanReadsInPieces(path);
  }
  catch (const std::exception&)
  {
    return true;
  }
}
} // namespace

vtkScanReader::vtkScanReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkScanReader::~vtkScanReader()
{
  this->SetFileName(nullptr);
  this->SetColumns(nullptr);
}

bool vtkScanReader::CanReadFile(const char* fileName)
{
  return fileName &&
    (pointdetail::scan::ScanFormatFromPath(fileName) != pointdetail::scan::ScanFormat::Unknown ||
      IsVtp(fileName));
}

int vtkScanReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkScanReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName to read");
    return 0;
  }
  const std::string path = this->FileName;
  pointdetail::scan::ScanPiece piece;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
  {
    piece.Count = static_cast<std::size_t>(
      std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())));
    piece.Index = static_cast<std::size_t>(
      std::clamp(outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()), 0,
        static_cast<int>(piece.Count) - 1));
  }
  if (piece.Index > 0 && !ReadsInPieces(path))
  {
    return 1; // (piece 0 reads the whole file)
  }
  if (IsVtp(path))
  {
    auto reader = vtkSmartPointer<vtkPointDetailXMLPolyDataReader>::New();
    reader->SetFileName(this->FileName);
    reader->Update();
    if (reader->GetErrorCode() != 0 || !reader->GetOutput())
    {
      vtkErrorMacro("cannot read '" << path << "' as VTK XML polydata");
      return 0;
    }
    output->ShallowCopy(reader->GetOutput());
    return 1;
  }
  try
  {
    pointdetail::scan::ScanReadOptions options;
    options.Columns = this->Columns ? this->Columns : "";
    options.Piece = piece;
    pointdetail::scan::PointTable table = pointdetail::scan::ReadScan(
      path, options, [this](double fraction) { this->UpdateProgress(0.9 * fraction); });
    const vtkIdType filePoints = static_cast<vtkIdType>(
      table.FilePoints > 0 ? table.FilePoints : static_cast<std::uint64_t>(table.Size()));
    output->ShallowCopy(pointdetail::vtk::PolyDataFromScanTable(table));
    vtkPointDetailData::RecordFilePointCount(output, filePoints);
  }
  catch (const pointdetail::Error& error)
  {
    vtkErrorMacro(<< error.what());
    return 0;
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("not enough memory to read '" << path << "'");
    return 0;
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro("cannot read '" << path << "': " << error.what());
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkScanReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Columns: " << (this->Columns ? this->Columns : "(from the file)") << "\n";
}
