#include "vtkScanWriter.h"

#include "Error.h"
#include "ScanFile.h"
#include "vtkScanTable.h"

#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkScanWriter);

vtkScanWriter::vtkScanWriter() = default;

vtkScanWriter::~vtkScanWriter()
{
  this->SetFileName(nullptr);
}

bool vtkScanWriter::CanWriteFile(const char* fileName)
{
  const auto format = fileName ? pointdetail::scan::ScanFormatFromPath(fileName)
                               : pointdetail::scan::ScanFormat::Unknown;
  using pointdetail::scan::ScanFormat;
  // (PLY, OBJ and OFF are read here, written by the point set files)
  return format != ScanFormat::Unknown && format != ScanFormat::Laz && format != ScanFormat::Ply &&
    format != ScanFormat::Obj && format != ScanFormat::Off;
}

int vtkScanWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

void vtkScanWriter::WriteData()
{
  auto* input = vtkPointSet::SafeDownCast(this->GetInput());
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName to write");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("cannot write '" << this->FileName << "': the input has no points");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  try
  {
    // a vtkPointSet other than polydata: its points and point arrays, as polydata
    vtkSmartPointer<vtkPolyData> points = vtkSmartPointer<vtkPolyData>::New();
    points->SetPoints(input->GetPoints());
    points->GetPointData()->ShallowCopy(input->GetPointData());
    points->GetFieldData()->ShallowCopy(input->GetFieldData());
    const pointdetail::scan::PointTable table = pointdetail::vtk::ScanTableFromPolyData(points);
    pointdetail::scan::ScanWriteOptions options;
    options.Las.PointFormat = this->LASPointFormat;
    options.Las.Resolution = this->LASResolution;
    options.Pcd = static_cast<pointdetail::scan::PcdEncoding>(this->PCDEncoding);
    pointdetail::scan::WriteScan(
      table, this->FileName, options, [this](double fraction) { this->UpdateProgress(fraction); });
  }
  catch (const pointdetail::Error& error)
  {
    vtkErrorMacro(<< error.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("not enough memory to write '" << this->FileName << "'");
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro("cannot write '" << this->FileName << "': " << error.what());
    this->SetErrorCode(vtkErrorCode::UnknownError);
  }
}

void vtkScanWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "LASPointFormat: " << this->LASPointFormat << "\n";
  os << indent << "LASResolution: " << this->LASResolution << "\n";
  os << indent << "PCDEncoding: " << this->PCDEncoding << "\n";
}
