/**
 * @class   vtkScanReader
 * @brief   reads a point cloud from the files scanners and their software write
 *
 * The format comes from the extension of FileName (case-insensitive):
 * - .las: ASPRS LAS 1.0 to 1.4, point data record formats 0 to 10 (scale and offset applied,
 *   variable-length records kept); .laz is refused with how to convert it;
 * - .e57: ASTM E57, every scan of data3D (cartesian or spherical, Float or ScaledInteger), moved
 *   by its pose into the file's frame;
 * - .pcd: PCL's PCD 0.7, ascii, binary or binary_compressed (LZF);
 * - .pts, .ptx: Leica's text formats (PTX: each scan's transform applied);
 * - .xyz, .txt, .asc, .csv: columns of text, named by a header line or by Columns;
 * - .ply: Stanford PLY, ascii or binary, read in bulk: every vertex property (under its name
 *   when it is none of x y z, normals, colours, texture coordinates) and the faces;
 * - .obj: Wavefront OBJ, the vertices (with their colours when each has one), normals, texture
 *   coordinates and faces;
 * - .off: Geomview OFF and its ST, C and N variants, the faces;
 * - .vtp: VTK XML polydata, every array (vtkPointDetailXMLPolyDataReader).
 *
 * Output: a vtkPolyData with double points and one vertex cell a point (a mesh's faces
 * instead, for PLY, OBJ and OFF), and the file's
 * attributes as named point arrays: `Colors` (uint8 RGB or RGBA, the active scalars),
 * `Intensity`, `Normals` (the active normals), `Classification`, `GPSTime`, `ReturnNumber`,
 * and every other field under its own name and type (LAS: NumberOfReturns, ScanAngleRank,
 * PointSourceId, Colors16 - the file's 16-bit colours -, the extra bytes...; E57: RowIndex,
 * ColumnIndex, TimeStamp...; E57 and PTX: ScanIndex, which scan a point came from).
 * What a format keeps to write the points back alike is field data of uint8 values
 * (`LASHeader`, `LASVariableLengthRecords`, `LASExtendedVariableLengthRecords`, `PCDFields`,
 * `PCDViewpoint`, `PTXScanHeaders`, `E57ScanPoses`, `E57ScanNames`), which vtkScanWriter uses.
 *
 * Field data `FilePointCount` holds the number of points the file has.
 *
 * Split over processes (an update of piece k of N, as each rank of a pvbatch run asks), a LAS
 * file and a binary PLY point cloud are read a piece per process: run k of N runs of about equal
 * length of the file's points, in the file's order, each process reading its records alone. The
 * other formats are read whole by piece 0 and give the other pieces no points.
 *
 * A missing, malformed or truncated file fails the update with an error that names the file
 * (and the line of a text file) and what is wrong.
 *
 * @sa vtkScanWriter
 */
#ifndef vtkScanReader_h
#define vtkScanReader_h

#include "PointDetailFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

class POINTDETAILFILTERS_EXPORT vtkScanReader : public vtkPolyDataAlgorithm
{
public:
  static vtkScanReader* New();
  vtkTypeMacro(vtkScanReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The names of a text file's columns, separated by commas or spaces ("x,y,z,r,g,b,intensity";
   * "_" skips a column). Empty (the default): from the file's header line, else from the number
   * of values a line (3: x y z; 4: x y z intensity; 6: x y z nx ny nz, PTS: x y z r g b;
   * 7: x y z intensity r g b).
   */
  vtkSetStringMacro(Columns);
  vtkGetStringMacro(Columns);
  ///@}

  /// True when FileName's extension is one this reader knows (for ParaView's reader factory).
  static bool CanReadFile(const char* fileName);

protected:
  vtkScanReader();
  ~vtkScanReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  char* FileName = nullptr;
  char* Columns = nullptr;

  vtkScanReader(const vtkScanReader&) = delete;
  void operator=(const vtkScanReader&) = delete;
};

#endif
