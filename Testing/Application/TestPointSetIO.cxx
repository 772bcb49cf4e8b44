// Point set files: round trips in every format, a real model, bad input and safe writes.
#include "PointSetIO.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include <sys/resource.h>
#include <sys/stat.h>

using namespace pointdetail;

namespace
{

std::string SharedDataPath(const std::string& file)
{
  const char* dir = std::getenv("POINTDETAIL_SHARED_DATA_DIR");
  return std::string(dir ? dir : POINTDETAIL_SHARED_DATA_DIR) + "/" + file;
}

std::string ReadText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

// Points on a wavy sphere with exact float coordinates, unit float normals and colours; no
// cells (the readers must add vertex cells).
vtkSmartPointer<vtkPolyData> MakePointCloud(int n)
{
  vtkNew<vtkPoints> points; // float: PLY stores float, so binary round trips are exact
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("RGB");
  colors->SetNumberOfComponents(3);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = golden * i;
    const double d[3] = { r * std::cos(phi), r * std::sin(phi), z };
    const double radius = 2.5 + 0.1 * std::sin(7 * phi);
    points->InsertNextPoint(radius * d[0] + 0.125, radius * d[1] - 3.0, radius * d[2] + 1e3);
    normals->InsertNextTuple(d);
    colors->InsertNextTuple3(i % 256, (7 * i) % 256, 255 - i % 256);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->GetPointData()->SetNormals(normals);
  data->GetPointData()->SetScalars(colors);
  return data;
}

// A height field over an n x n grid, two triangles a square, with float normals.
vtkSmartPointer<vtkPolyData> MakeTriangleMesh(int n)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double x = i / double(n - 1), y = j / double(n - 1);
      points->InsertNextPoint(x, y, 0.1 * std::sin(3 * x) * std::cos(2 * y));
      const double g[3] = { -0.3 * std::cos(3 * x) * std::cos(2 * y),
        0.2 * std::sin(3 * x) * std::sin(2 * y), 1.0 };
      const double length = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      normals->InsertNextTuple3(g[0] / length, g[1] / length, g[2] / length);
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const vtkIdType a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      const vtkIdType first[3] = { a, b, d }, second[3] = { a, d, c };
      polys->InsertNextCell(3, first);
      polys->InsertNextCell(3, second);
    }
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetPointData()->SetNormals(normals);
  return data;
}

void ExpectSamePoints(vtkPolyData* expected, vtkPolyData* actual, double tolerance)
{
  ASSERT_EQ(actual->GetNumberOfPoints(), expected->GetNumberOfPoints());
  double largest = 0;
  for (vtkIdType i = 0; i < expected->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    expected->GetPoint(i, p);
    actual->GetPoint(i, q);
    for (int c = 0; c < 3; ++c)
    {
      largest = std::max(largest, std::abs(p[c] - q[c]));
    }
  }
  if (tolerance == 0)
  {
    EXPECT_EQ(largest, 0.0);
  }
  else
  {
    EXPECT_LE(largest, tolerance);
  }
}

void ExpectSameNormals(vtkPolyData* expected, vtkPolyData* actual, double tolerance)
{
  vtkDataArray* normals = actual->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr) << "the normals were not kept";
  ASSERT_EQ(normals->GetNumberOfTuples(), expected->GetNumberOfPoints());
  vtkDataArray* original = expected->GetPointData()->GetNormals();
  double largest = 0;
  for (vtkIdType i = 0; i < expected->GetNumberOfPoints(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      largest =
        std::max(largest, std::abs(original->GetComponent(i, c) - normals->GetComponent(i, c)));
    }
  }
  EXPECT_LE(largest, tolerance);
}

void ExpectSamePolygons(vtkPolyData* expected, vtkPolyData* actual)
{
  ASSERT_EQ(actual->GetNumberOfPolys(), expected->GetNumberOfPolys());
  vtkNew<vtkIdList> a, b;
  for (vtkIdType f = 0; f < expected->GetNumberOfPolys(); ++f)
  {
    expected->GetPolys()->GetCellAtId(f, a);
    actual->GetPolys()->GetCellAtId(f, b);
    ASSERT_EQ(a->GetNumberOfIds(), b->GetNumberOfIds()) << "polygon " << f;
    for (vtkIdType k = 0; k < a->GetNumberOfIds(); ++k)
    {
      ASSERT_EQ(a->GetId(k), b->GetId(k)) << "polygon " << f;
    }
  }
}

// `data` as the pipeline's filters leave it: double normals, the 2-component double array "UV"
// as the texture coordinates, and arrays no format but VTP knows (vtkIdType, int, double).
vtkSmartPointer<vtkPolyData> WithPipelineArrays(vtkPolyData* data)
{
  const vtkIdType n = data->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->DeepCopy(data->GetPointData()->GetNormals());
  vtkNew<vtkDoubleArray> uv;
  uv->SetName("UV");
  uv->SetNumberOfComponents(2);
  vtkNew<vtkIdTypeArray> originalIds;
  originalIds->SetName("OriginalIds");
  vtkNew<vtkIntArray> boundary;
  boundary->SetName("BoundaryIndex");
  vtkNew<vtkDoubleArray> detail;
  detail->SetName("Detail");
  detail->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    uv->InsertNextTuple2(0.25 * p[0] + 0.5, 0.125 * p[1] + 0.5);
    originalIds->InsertNextValue(3 * i + 1);
    boundary->InsertNextValue(static_cast<int>(i % 5) - 1);
    detail->InsertNextTuple3(0.1 * i, -0.01 * i, 1e-3 * p[2]);
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(data);
  vtkPointData* pd = result->GetPointData();
  pd->SetNormals(normals);
  pd->SetTCoords(uv);
  pd->AddArray(originalIds);
  pd->AddArray(boundary);
  pd->AddArray(detail);
  return result;
}

// The largest difference between two arrays of the same shape.
double LargestDifference(vtkDataArray* expected, vtkDataArray* actual)
{
  EXPECT_EQ(actual->GetNumberOfTuples(), expected->GetNumberOfTuples());
  EXPECT_EQ(actual->GetNumberOfComponents(), expected->GetNumberOfComponents());
  double largest = 0;
  for (vtkIdType i = 0; i < std::min(expected->GetNumberOfTuples(), actual->GetNumberOfTuples());
       ++i)
  {
    for (int c = 0;
         c < std::min(expected->GetNumberOfComponents(), actual->GetNumberOfComponents()); ++c)
    {
      largest =
        std::max(largest, std::abs(expected->GetComponent(i, c) - actual->GetComponent(i, c)));
    }
  }
  return largest;
}

// What each format promises to keep.
struct FormatCase
{
  const char* Extension;
  double PointTolerance; // 0: exact
  bool KeepsNormals;
  bool KeepsColors;
  bool KeepsFaces;
  bool KeepsTextureCoordinates; // of a mesh
};

// names the case in test listings (gtest would print the bytes)
void PrintTo(const FormatCase& format, std::ostream* out)
{
  *out << format.Extension;
}

const FormatCase Formats[] = {
  { ".ply", 0.0, true, true, true, true },
  { ".obj", 1e-6, true, false, true, true },
  { ".off", 1e-6, true, true, true, false },
  { ".xyz", 1e-6, true, false, false, false },
  { ".vtp", 0.0, true, true, true, true },
};

// A fresh directory for each test, removed afterwards.
class PointSetIOTest : public ::testing::TestWithParam<FormatCase>
{
protected:
  void SetUp() override
  {
    std::string pattern =
      (std::filesystem::temp_directory_path() / "pointdetail-io-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    this->Directory = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(this->Directory); }

  std::string Path(const std::string& name) const { return this->Directory + "/" + name; }

  // The names in the directory other than `keep` (left-over temporary files).
  std::vector<std::string> OtherFiles(const std::string& keep) const
  {
    std::vector<std::string> others;
    for (const auto& entry : std::filesystem::directory_iterator(this->Directory))
    {
      if (entry.path().filename() != keep)
      {
        others.push_back(entry.path().filename().string());
      }
    }
    return others;
  }

  std::string Directory;
};

using PointSetRoundTrip = PointSetIOTest;

} // namespace

TEST_P(PointSetRoundTrip, PointCloudWithNormals)
{
  const FormatCase format = GetParam();
  auto cloud = MakePointCloud(500);
  const std::string path = this->Path(std::string("cloud") + format.Extension);
  std::string error;
  ASSERT_TRUE(io::WritePointSet(cloud, path, error)) << error;
  EXPECT_TRUE(error.empty());
  EXPECT_TRUE(this->OtherFiles("cloud" + std::string(format.Extension)).empty());

  auto read = io::ReadPointSet(path, error);
  ASSERT_NE(read, nullptr) << error;
  ExpectSamePoints(cloud, read, format.PointTolerance);
  // coordinates near 1000 in float: the text must carry all of a float's digits
  ExpectSameNormals(cloud, read, format.PointTolerance == 0 ? 0.0 : 1e-6);
  EXPECT_EQ(read->GetNumberOfVerts(), cloud->GetNumberOfPoints()) << "one vertex cell a point";
  EXPECT_EQ(read->GetNumberOfPolys(), 0);
  if (format.KeepsColors)
  {
    auto* colors = vtkUnsignedCharArray::SafeDownCast(read->GetPointData()->GetScalars());
    ASSERT_NE(colors, nullptr) << "the colours were not kept";
    ASSERT_EQ(colors->GetNumberOfComponents(), 3);
    auto* original = vtkUnsignedCharArray::SafeDownCast(cloud->GetPointData()->GetScalars());
    for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_EQ(colors->GetTypedComponent(i, c), original->GetTypedComponent(i, c));
      }
    }
  }
}

TEST_P(PointSetRoundTrip, TriangleMesh)
{
  const FormatCase format = GetParam();
  auto mesh = MakeTriangleMesh(6);
  const std::string path = this->Path(std::string("mesh") + format.Extension);
  std::string error;
  ASSERT_TRUE(io::WritePointSet(mesh, path, error)) << error;
  auto read = io::ReadPointSet(path, error);
  ASSERT_NE(read, nullptr) << error;
  ExpectSamePoints(mesh, read, format.PointTolerance);
  if (format.KeepsNormals)
  {
    ExpectSameNormals(mesh, read, format.PointTolerance == 0 ? 0.0 : 1e-6);
  }
  if (format.KeepsFaces)
  {
    ExpectSamePolygons(mesh, read);
    EXPECT_EQ(read->GetNumberOfVerts(), 0);
  }
  else
  {
    EXPECT_EQ(read->GetNumberOfPolys(), 0);
    EXPECT_EQ(read->GetNumberOfVerts(), mesh->GetNumberOfPoints());
  }
}

TEST_P(PointSetRoundTrip, UpperCaseExtension)
{
  std::string extension = GetParam().Extension;
  for (char& c : extension)
  {
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  auto cloud = MakePointCloud(20);
  const std::string path = this->Path("Cloud" + extension);
  std::string error;
  ASSERT_TRUE(io::WritePointSet(cloud, path, error)) << error;
  auto read = io::ReadPointSet(path, error);
  ASSERT_NE(read, nullptr) << error;
  EXPECT_EQ(read->GetNumberOfPoints(), 20);
}

// The pipeline's filters give double normals and double texture coordinates ("UV"), which made
// vtkPLYWriter crash (it takes them for float arrays), and arrays of types no format but VTP
// knows. Every format writes such data and reads it back, keeping what it promises.
TEST_P(PointSetRoundTrip, DoubleNormalsTextureCoordinatesAndExtraArrays)
{
  const FormatCase format = GetParam();
  for (const bool isMesh : { false, true })
  {
    SCOPED_TRACE(isMesh ? "mesh" : "point cloud");
    auto data = WithPipelineArrays(isMesh ? MakeTriangleMesh(6) : MakePointCloud(200));
    const std::string path =
      this->Path(std::string(isMesh ? "mesh" : "cloud") + "-pipeline" + format.Extension);
    std::string error;
    ASSERT_TRUE(io::WritePointSet(data, path, error)) << error;
    auto read = io::ReadPointSet(path, error);
    ASSERT_NE(read, nullptr) << error;
    ExpectSamePoints(data, read, format.PointTolerance);
    if (format.KeepsNormals)
    {
      // double normals go through float in PLY, OBJ keeps them in full
      ExpectSameNormals(data, read, 1e-6);
    }
    if (isMesh && format.KeepsFaces)
    {
      ExpectSamePolygons(data, read);
    }
    if (isMesh && format.KeepsTextureCoordinates)
    {
      vtkDataArray* uv = read->GetPointData()->GetTCoords();
      ASSERT_NE(uv, nullptr) << "the texture coordinates were not kept";
      EXPECT_LE(LargestDifference(data->GetPointData()->GetTCoords(), uv), 1e-6);
    }
    // the data written from is left as it was
    EXPECT_EQ(data->GetPointData()->GetTCoords()->GetDataType(), VTK_DOUBLE);
    EXPECT_EQ(data->GetPointData()->GetNormals()->GetDataType(), VTK_DOUBLE);
    if (std::string(format.Extension) == ".vtp")
    {
      // VTP keeps every array with its type
      for (const char* name : { "UV", "OriginalIds", "BoundaryIndex", "Detail" })
      {
        SCOPED_TRACE(name);
        vtkDataArray* original = data->GetPointData()->GetArray(name);
        vtkDataArray* kept = read->GetPointData()->GetArray(name);
        ASSERT_NE(kept, nullptr);
        EXPECT_EQ(kept->GetDataType(), original->GetDataType());
        EXPECT_EQ(LargestDifference(original, kept), 0.0);
      }
      EXPECT_NE(
        vtkIdTypeArray::SafeDownCast(read->GetPointData()->GetArray("OriginalIds")), nullptr);
    }
  }
}

// Texture coordinates of other than 2 components (3D textures, or a single coordinate) are left
// out where the writers cannot take them (VTK's OBJ writer wrote past its buffer) rather than
// written wrong; the rest is kept.
TEST_P(PointSetRoundTrip, TextureCoordinatesOfOtherThanTwoComponents)
{
  const FormatCase format = GetParam();
  for (const int components : { 1, 3 })
  {
    SCOPED_TRACE(std::to_string(components) + " texture coordinate components");
    auto data = WithPipelineArrays(MakeTriangleMesh(5));
    vtkNew<vtkDoubleArray> tcoords;
    tcoords->SetName("UVW");
    tcoords->SetNumberOfComponents(components);
    tcoords->SetNumberOfTuples(data->GetNumberOfPoints());
    tcoords->Fill(0.5);
    data->GetPointData()->SetTCoords(tcoords);

    const std::string path = this->Path("uvw" + std::to_string(components) + format.Extension);
    std::string error;
    ASSERT_TRUE(io::WritePointSet(data, path, error)) << error;
    auto read = io::ReadPointSet(path, error);
    ASSERT_NE(read, nullptr) << error;
    ExpectSamePoints(data, read, format.PointTolerance);
    ExpectSameNormals(data, read, 1e-6);
    if (format.KeepsFaces)
    {
      ExpectSamePolygons(data, read);
    }
    vtkDataArray* kept = read->GetPointData()->GetTCoords();
    if (std::string(format.Extension) == ".vtp")
    {
      ASSERT_NE(kept, nullptr);
      EXPECT_EQ(kept->GetNumberOfComponents(), components);
    }
    else
    {
      EXPECT_EQ(kept, nullptr);
    }
  }
}

// Arrays with fewer tuples than there are points (or cells): the normals and texture coordinates
// are left out (VTK's OBJ writer read past them), and so are such arrays in VTP (the reader refused
// the whole file); the points, the faces and the other arrays are kept.
TEST_P(PointSetRoundTrip, ArraysShorterThanThePoints)
{
  const FormatCase format = GetParam();
  auto data = WithPipelineArrays(MakeTriangleMesh(5));
  const vtkIdType n = data->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n - 1);
  normals->Fill(0.5);
  data->GetPointData()->SetNormals(normals);
  vtkNew<vtkDoubleArray> uv;
  uv->SetName("UV");
  uv->SetNumberOfComponents(2);
  uv->SetNumberOfTuples(n / 2);
  uv->Fill(0.5);
  data->GetPointData()->SetTCoords(uv);
  vtkNew<vtkIntArray> shortCells;
  shortCells->SetName("ShortCellArray");
  shortCells->SetNumberOfTuples(data->GetNumberOfCells() - 1);
  shortCells->Fill(7);
  data->GetCellData()->AddArray(shortCells);

  const std::string path = this->Path(std::string("short") + format.Extension);
  std::string error;
  ASSERT_TRUE(io::WritePointSet(data, path, error)) << error;
  auto read = io::ReadPointSet(path, error);
  ASSERT_NE(read, nullptr) << error;
  ExpectSamePoints(data, read, format.PointTolerance);
  if (format.KeepsFaces)
  {
    ExpectSamePolygons(data, read);
  }
  EXPECT_EQ(read->GetPointData()->GetNormals(), nullptr);
  EXPECT_EQ(read->GetPointData()->GetTCoords(), nullptr);
  if (std::string(format.Extension) == ".vtp")
  {
    EXPECT_EQ(read->GetCellData()->GetArray("ShortCellArray"), nullptr);
    ASSERT_NE(read->GetPointData()->GetArray("OriginalIds"), nullptr);
    EXPECT_EQ(LargestDifference(data->GetPointData()->GetArray("OriginalIds"),
                read->GetPointData()->GetArray("OriginalIds")),
      0.0);
  }
}

// A real I/O error in the middle of the write (the file size limit, as on a full disk) must
// leave the existing file as it was and no temporary file behind.
TEST_P(PointSetRoundTrip, FailedWriteKeepsTheExistingFile)
{
  const std::string name = std::string("target") + GetParam().Extension;
  const std::string path = this->Path(name);
  const std::string original = "the original contents\n";
  WriteText(path, original);
  auto big = MakePointCloud(40000);

  std::signal(SIGXFSZ, SIG_IGN); // write() fails with EFBIG instead of killing us
  rlimit saved;
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit limited = saved;
  limited.rlim_cur = 16384;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  std::string error;
  const bool written = io::WritePointSet(big, path, error);
  setrlimit(RLIMIT_FSIZE, &saved);

  EXPECT_FALSE(written);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_EQ(ReadText(path), original);
  EXPECT_TRUE(this->OtherFiles(name).empty()) << "a temporary file was left behind";
}

INSTANTIATE_TEST_SUITE_P(Formats, PointSetRoundTrip, ::testing::ValuesIn(Formats),
  [](const ::testing::TestParamInfo<FormatCase>& info) {
    return std::string(info.param.Extension + 1);
  });

TEST_F(PointSetIOTest, FormatFromPath)
{
  EXPECT_EQ(io::FormatFromPath("a/b.c/scan.PLY"), io::FileFormat::PLY);
  EXPECT_EQ(io::FormatFromPath("x.Obj"), io::FileFormat::OBJ);
  EXPECT_EQ(io::FormatFromPath("x.off"), io::FileFormat::OFF);
  EXPECT_EQ(io::FormatFromPath("x.xyz"), io::FileFormat::XYZ);
  EXPECT_EQ(io::FormatFromPath("x.vtp"), io::FileFormat::VTP);
  EXPECT_EQ(io::FormatFromPath("x.stl"), io::FileFormat::Unknown);
  EXPECT_EQ(io::FormatFromPath("dir.ply/file"), io::FileFormat::Unknown);
  EXPECT_EQ(io::FormatFromPath(".ply"), io::FileFormat::Unknown);
  // the scanners' formats, through vtkScanReader (LAZ too: it is refused with how to convert it)
  EXPECT_EQ(io::FormatFromPath("x.LAS"), io::FileFormat::Scan);
  EXPECT_EQ(io::FormatFromPath("x.e57"), io::FileFormat::Scan);
  EXPECT_EQ(io::FormatFromPath("x.laz"), io::FileFormat::Scan);
  EXPECT_EQ(io::FormatFromPath("x.csv"), io::FileFormat::Scan);
  EXPECT_EQ(io::SupportedExtensions().size(), 13u);
}

// A binary PLY mesh whose faces are their corners alone is read in bulk (double points, the
// faces as they were); one whose faces carry colours of their own goes to vtkPLYReader, which
// keeps them as cell data
TEST_F(PointSetIOTest, BinaryPlyMeshesInBulkUnlessTheirFacesHoldMore)
{
  std::string error;
  auto mesh = MakeTriangleMesh(5);
  ASSERT_TRUE(io::WritePointSet(mesh, this->Path("mesh.ply"), error)) << error;
  auto read = io::ReadPointSet(this->Path("mesh.ply"), error);
  ASSERT_NE(read, nullptr) << error;
  EXPECT_EQ(read->GetPoints()->GetDataType(), VTK_DOUBLE) << "not read in bulk";
  ExpectSamePoints(mesh, read, 0.0);
  ExpectSamePolygons(mesh, read);

  std::string data = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                     "property float y\nproperty float z\nelement face 1\n"
                     "property list uchar int vertex_indices\nproperty uchar red\n"
                     "property uchar green\nproperty uchar blue\nend_header\n";
  const float corners[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  data.append(reinterpret_cast<const char*>(corners), sizeof(corners));
  const int face[3] = { 0, 1, 2 };
  data += '\x03';
  data.append(reinterpret_cast<const char*>(face), sizeof(face));
  data += std::string("\x0a\x14\x1e", 3);
  WriteText(this->Path("coloured.ply"), data);
  read = io::ReadPointSet(this->Path("coloured.ply"), error);
  ASSERT_NE(read, nullptr) << error;
  ASSERT_EQ(read->GetNumberOfPolys(), 1);
  vtkDataArray* colours = read->GetCellData()->GetScalars();
  ASSERT_NE(colours, nullptr) << "the face's colour was lost";
  EXPECT_EQ(colours->GetComponent(0, 1), 20);
}

TEST_F(PointSetIOTest, RealModelThroughPlyAndOff)
{
  const std::string source = SharedDataPath("spot.obj");
  std::string error;
  auto spot = io::ReadPointSet(source, error);
  ASSERT_NE(spot, nullptr) << error;
  // the file's vertices, although its texture indices differ from its vertex indices (VTK's
  // reader alone gives each face corner a point of its own)
  std::istringstream lines(ReadText(source));
  vtkIdType vertexLines = 0, faceLines = 0;
  for (std::string line; std::getline(lines, line);)
  {
    vertexLines += line.rfind("v ", 0) == 0 ? 1 : 0;
    faceLines += line.rfind("f ", 0) == 0 ? 1 : 0;
  }
  EXPECT_GT(vertexLines, 1000);
  EXPECT_EQ(spot->GetNumberOfPoints(), vertexLines);
  EXPECT_EQ(spot->GetNumberOfPolys(), faceLines);
  EXPECT_EQ(spot->GetNumberOfVerts(), 0);

  for (const char* extension : { ".ply", ".off" })
  {
    SCOPED_TRACE(extension);
    const std::string path = this->Path(std::string("spot") + extension);
    ASSERT_TRUE(io::WritePointSet(spot, path, error)) << error;
    auto read = io::ReadPointSet(path, error);
    ASSERT_NE(read, nullptr) << error;
    // PLY stores float; spot's coordinates are below 2, so float is within 1e-6
    ExpectSamePoints(spot, read, 1e-6);
    ExpectSamePolygons(spot, read);
  }
}

TEST_F(PointSetIOTest, MissingFileAndUnknownExtension)
{
  std::string error;
  EXPECT_EQ(io::ReadPointSet(this->Path("nothing.ply"), error), nullptr);
  EXPECT_NE(error.find(this->Path("nothing.ply")), std::string::npos) << error;
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;

  WriteText(this->Path("model.stl"), "solid x\nendsolid x\n");
  EXPECT_EQ(io::ReadPointSet(this->Path("model.stl"), error), nullptr);
  EXPECT_NE(error.find("unknown file extension '.stl'"), std::string::npos) << error;
  EXPECT_NE(error.find("model.stl"), std::string::npos) << error;

  EXPECT_FALSE(io::WritePointSet(MakePointCloud(3), this->Path("out.stl"), error));
  EXPECT_NE(error.find("unknown file extension"), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(this->Path("out.stl")));

  EXPECT_EQ(io::ReadPointSet(this->Path("noextension"), error), nullptr);
  EXPECT_NE(error.find("no file extension"), std::string::npos) << error;

  std::filesystem::create_directory(this->Path("folder.ply"));
  EXPECT_EQ(io::ReadPointSet(this->Path("folder.ply"), error), nullptr);
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
}

namespace
{
// Reads `text` as a file called `name` and expects a failure whose message holds `expected`.
::testing::AssertionResult FailsWith(const std::string& directory, const std::string& name,
  const std::string& text, const std::string& expected)
{
  const std::string path = directory + "/" + name;
  WriteText(path, text);
  std::string error;
  auto data = io::ReadPointSet(path, error);
  if (data)
  {
    return ::testing::AssertionFailure()
      << name << " was read (" << data->GetNumberOfPoints() << " points)";
  }
  if (error.find(path) == std::string::npos || error.find(expected) == std::string::npos)
  {
    return ::testing::AssertionFailure() << "message '" << error << "' lacks '" << expected << "'";
  }
  return ::testing::AssertionSuccess() << error;
}
} // namespace

TEST_F(PointSetIOTest, MalformedOff)
{
  const std::string& d = this->Directory;
  EXPECT_TRUE(FailsWith(d, "a.off", "", "empty file"));
  EXPECT_TRUE(FailsWith(d, "a.off", "PLY\n3 1 0\n", "a.off:1: expected an OFF header"));
  EXPECT_TRUE(FailsWith(d, "a.off", "4OFF\n3 1 0\n", "not supported"));
  EXPECT_TRUE(FailsWith(d, "a.off", "OFF BINARY\n", "binary OFF"));
  EXPECT_TRUE(FailsWith(d, "a.off", "OFF\n3 one 0\n", "a.off:2: expected the counts"));
  EXPECT_TRUE(FailsWith(d, "a.off", "OFF\n# comment\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",
    "a.off:5: 'x' is not a finite number"));
  EXPECT_TRUE(FailsWith(d, "a.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n",
    "a.off:4: a vertex of a OFF file needs 3 numbers, found 2"));
  EXPECT_TRUE(FailsWith(d, "a.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0\n0 1 0 0 0 1\n3 0 1 2\n",
    "a.off:4: a vertex of a NOFF file needs 6 numbers"));
  EXPECT_TRUE(FailsWith(d, "a.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
    "a.off:6: vertex index 3 out of range"));
  EXPECT_TRUE(FailsWith(d, "a.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n",
    "a.off:6: a face of 3 vertices needs 3 indices"));
  EXPECT_TRUE(FailsWith(d, "a.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n0 1 2\n",
    "a.off:6: a face must start with its number of vertices"));
  EXPECT_TRUE(FailsWith(d, "a.off", "OFF\n3 1 0\n0 0 nan\n1 0 0\n0 1 0\n3 0 1 2\n",
    "a.off:3: 'nan' is not a finite number"));
  // truncated: in the vertices, in the faces
  EXPECT_TRUE(FailsWith(d, "a.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "expected 3 vertices, found 2"));
  EXPECT_TRUE(FailsWith(
    d, "a.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "expected 2 faces, found 1"));
  EXPECT_TRUE(FailsWith(d, "a.off", "OFF\n0 0 0\n", "contains no points"));
}

TEST_F(PointSetIOTest, OffVariants)
{
  // NOFF normals, COFF colours as bytes and as fractions, counts on the header line, comments
  WriteText(this->Path("n.off"),
    "NOFF # normals\n3 1 3\n0 0 0  0 0 1\n1 0 0 0 0 1\n"
    "0 1 0 0 0 1\n\n3 0 1 2\n");
  WriteText(this->Path("c.off"),
    "COFF 4 2 5\n0 0 0 255 0 0 255\n1 0 0 0 255 0 128\n"
    "1 1 0 0 0 255 255\n0 1 0 0.5 0.5 0.5 1.0\n3 0 1 2\n4 0 2 3 1 0 0\n");
  std::string error;
  auto n = io::ReadPointSet(this->Path("n.off"), error);
  ASSERT_NE(n, nullptr) << error;
  ASSERT_NE(n->GetPointData()->GetNormals(), nullptr);
  EXPECT_EQ(n->GetPointData()->GetNormals()->GetComponent(1, 2), 1.0);
  EXPECT_EQ(n->GetNumberOfPolys(), 1);

  auto c = io::ReadPointSet(this->Path("c.off"), error);
  ASSERT_NE(c, nullptr) << error;
  EXPECT_EQ(c->GetNumberOfPoints(), 4);
  EXPECT_EQ(c->GetNumberOfPolys(), 2);
  auto* colors = vtkUnsignedCharArray::SafeDownCast(c->GetPointData()->GetScalars());
  ASSERT_NE(colors, nullptr);
  ASSERT_EQ(colors->GetNumberOfComponents(), 4);
  EXPECT_EQ(colors->GetTypedComponent(0, 0), 255);
  EXPECT_EQ(colors->GetTypedComponent(1, 3), 128);
  EXPECT_EQ(colors->GetTypedComponent(3, 0), 128); // 0.5 of 255, rounded
  EXPECT_EQ(colors->GetTypedComponent(3, 3), 255);

  // written back as COFF (colours are bytes there) and read again unchanged
  ASSERT_TRUE(io::WritePointSet(c, this->Path("c2.off"), error)) << error;
  EXPECT_EQ(ReadText(this->Path("c2.off")).substr(0, 5), "COFF\n");
  auto again = io::ReadPointSet(this->Path("c2.off"), error);
  ASSERT_NE(again, nullptr) << error;
  auto* colorsAgain = vtkUnsignedCharArray::SafeDownCast(again->GetPointData()->GetScalars());
  ASSERT_NE(colorsAgain, nullptr);
  for (vtkIdType i = 0; i < 4; ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      EXPECT_EQ(colorsAgain->GetTypedComponent(i, k), colors->GetTypedComponent(i, k));
    }
  }
}

TEST_F(PointSetIOTest, MalformedXyz)
{
  const std::string& d = this->Directory;
  EXPECT_TRUE(FailsWith(d, "a.xyz", "", "contains no points"));
  EXPECT_TRUE(FailsWith(d, "a.xyz", "# only a comment\n\n", "contains no points"));
  EXPECT_TRUE(
    FailsWith(d, "a.xyz", "0 0 0\n1 1 1\n1 2 abc\n", "a.xyz:3: 'abc' is not a finite number"));
  EXPECT_TRUE(FailsWith(d, "a.xyz", "0 0 0\n1 1 1 # ok\n1 2 3 0 0 1\n",
    "a.xyz:3: expected 3 values like line 1, found 6"));
  EXPECT_TRUE(FailsWith(d, "a.xyz", "0 0 0 1 2\n", "a.xyz:1: 5 values a line: expected 'x y z'"));
  EXPECT_TRUE(FailsWith(d, "a.xyz", "0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 inf 0 0 1\n",
    "a.xyz:3: 'inf' is not a finite number"));
  EXPECT_TRUE(FailsWith(d, "a.xyz", "0 0 0\n1 1 1e999\n", "a.xyz:2: '1e999'"));
  // truncated inside the last line
  EXPECT_TRUE(FailsWith(d, "a.xyz", "0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0", "a.xyz:3: expected 6"));

  // comments, blank lines, tabs, commas and '+' are fine
  WriteText(this->Path("ok.xyz"), "# x y z\n\n1\t2\t3\n+4, 5, 6 # trailing\n-7 8e-1 .9\n");
  std::string error;
  auto ok = io::ReadPointSet(this->Path("ok.xyz"), error);
  ASSERT_NE(ok, nullptr) << error;
  ASSERT_EQ(ok->GetNumberOfPoints(), 3);
  double p[3];
  ok->GetPoint(2, p);
  EXPECT_EQ(p[0], -7.0);
  EXPECT_EQ(p[1], 0.8);
  EXPECT_EQ(p[2], 0.9);
  EXPECT_EQ(ok->GetPointData()->GetNormals(), nullptr);
}

// what vtkPLY misreads into a crash is refused with the reason (found by fuzzing: see
// Testing/Fuzz/regressions/ply); an ASCII file without its last newline is read whole
TEST_F(PointSetIOTest, PlyHeadersVtkWouldMisread)
{
  const std::string& d = this->Directory;
  const std::string vertex =
    "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string face = "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string body = "0 0 0\n1 0 0\n0 1 2\n";
  const auto ply = [](const std::string& header, const std::string& rest) {
    return "ply\nformat ascii 1.0\n" + header + "end_header\n" + rest;
  };
  EXPECT_TRUE(
    FailsWith(d, "a.ply", ply(vertex + "element face 1\nproperty uchar red\n", body + "7\n"),
      "need a list property 'vertex_indices'"));
  EXPECT_TRUE(FailsWith(d, "a.ply",
    ply("element junk 1\nproperty uchar q\n" + vertex, "5\n" + body), "comes before the vertex"));
  EXPECT_TRUE(FailsWith(d, "a.ply", ply(vertex + "\n", body), "an empty line in the PLY header"));
  EXPECT_TRUE(FailsWith(d, "a.ply",
    "ply\nformat ascii 1.0\nformat ascii 1.0\n" + vertex + "end_header\n" + body,
    "a second 'format' line"));
  EXPECT_TRUE(FailsWith(
    d, "a.ply", ply(vertex + "property\vfloat w\n", body), "control character (code 11)"));
  EXPECT_TRUE(FailsWith(d, "a.ply", ply(vertex + "property list uchar int l\n", body),
    "a list property in the vertices"));
  EXPECT_TRUE(FailsWith(d, "a.ply", ply(vertex + "comment " + std::string(5000, 'c') + "\n", body),
    "a line longer than 4000 bytes"));
  EXPECT_TRUE(FailsWith(d, "a.ply", ply(vertex + "element nothing 80000000000000\n", body),
    "'nothing' has no properties"));
  WriteText(this->Path("last.ply"), ply(vertex + face, body + "3 0 1 2"));
  std::string error;
  const auto read = io::ReadPointSet(this->Path("last.ply"), error);
  ASSERT_NE(read, nullptr) << error;
  EXPECT_EQ(read->GetNumberOfPoints(), 3);
  EXPECT_EQ(read->GetNumberOfPolys(), 1);
  EXPECT_EQ(read->GetPoint(2)[2], 2.0);
}

TEST_F(PointSetIOTest, MalformedAndTruncatedPly)
{
  const std::string& d = this->Directory;
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\nend_header\n";
  EXPECT_TRUE(FailsWith(d, "a.ply", "hello\n", "not a PLY file"));
  EXPECT_TRUE(
    FailsWith(d, "a.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", "no 'end_header'"));
  EXPECT_TRUE(FailsWith(d, "a.ply",
    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n",
    "need the properties x, y and z"));
  EXPECT_TRUE(FailsWith(d, "a.ply",
    "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n1\n", "a.ply:4:"));
  EXPECT_TRUE(FailsWith(
    d, "a.ply", header + "0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "a.ply:11: 'x' is not a valid number"));
  EXPECT_TRUE(FailsWith(d, "a.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n",
    "a.ply:13: vertex index 5 out of range"));
  EXPECT_TRUE(FailsWith(d, "a.ply", header + "0 0 0\n1 0 0 7\n0 1 0\n3 0 1 2\n",
    "a.ply:11: expected 3 values for a vertex, found 4"));
  // truncated ASCII (this made vtkPLY assert) and binary bodies
  EXPECT_TRUE(FailsWith(d, "a.ply", header + "0 0 0\n1 0 0\n", "truncated"));

  auto cloud = MakePointCloud(100);
  std::string error;
  ASSERT_TRUE(io::WritePointSet(cloud, this->Path("full.ply"), error)) << error;
  const std::string full = ReadText(this->Path("full.ply"));
  EXPECT_TRUE(FailsWith(d, "cut.ply", full.substr(0, full.size() / 2), "truncated"));
  EXPECT_TRUE(FailsWith(d, "cut.ply", full.substr(0, full.find("end_header") + 4),
    "unexpected 'end_' in the PLY header"));
  // a binary face index out of range: the last four bytes are the last face's last index
  ASSERT_TRUE(io::WritePointSet(MakeTriangleMesh(4), this->Path("mesh.ply"), error)) << error;
  std::string mesh = ReadText(this->Path("mesh.ply"));
  mesh.replace(mesh.size() - 4, 4, std::string("\x10\x00\x00\x00", 4));
  EXPECT_TRUE(FailsWith(d, "bad.ply", mesh, "refers to vertex 16 out of range (16 vertices)"));
  // all of the vertices but the last byte
  EXPECT_TRUE(FailsWith(d, "cut.ply", full.substr(0, full.size() - 1), "truncated"));
}

TEST_F(PointSetIOTest, ObjCornersWithTheirOwnTextureIndicesKeepTheVertices)
{
  WriteText(this->Path("split.obj"),
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0.1234567891\n"
    "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nvt 0.5 0.5\n"
    "f 1/1 2/2 3/3\nf 2/5 4/4 3/3\n");
  std::string error;
  auto data = io::ReadPointSet(this->Path("split.obj"), error);
  ASSERT_NE(data, nullptr) << error;
  ASSERT_EQ(data->GetNumberOfPoints(), 4);
  double p[3];
  data->GetPoint(3, p);
  EXPECT_EQ(p[2], 0.1234567891); // the file's value, not the reader's float
  ASSERT_EQ(data->GetNumberOfPolys(), 2);
  vtkNew<vtkIdList> cell;
  data->GetPolys()->GetCellAtId(1, cell);
  ASSERT_EQ(cell->GetNumberOfIds(), 3);
  EXPECT_EQ(cell->GetId(0), 1);
  EXPECT_EQ(cell->GetId(1), 3);
  EXPECT_EQ(cell->GetId(2), 2);
  // vertex 1 takes the texture coordinates of its first corner
  vtkDataArray* uv = data->GetPointData()->GetTCoords();
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(uv->GetComponent(1, 0), 1.0);
  EXPECT_EQ(uv->GetComponent(1, 1), 0.0);
}

// vtkOBJWriter takes a u of exactly -1 for "no texture coordinates" and left the 'vt' out, which
// misnumbered the texture indices of the faces after it (the write then failed as incomplete).
TEST_F(PointSetIOTest, ObjTextureCoordinateOfMinusOne)
{
  auto data = WithPipelineArrays(MakeTriangleMesh(4));
  vtkDataArray* uv = data->GetPointData()->GetTCoords();
  uv->SetComponent(5, 0, -1.0);
  uv->SetComponent(6, 1, -1.0);
  std::string error;
  ASSERT_TRUE(io::WritePointSet(data, this->Path("minus.obj"), error)) << error;
  auto read = io::ReadPointSet(this->Path("minus.obj"), error);
  ASSERT_NE(read, nullptr) << error;
  ExpectSamePolygons(data, read);
  ASSERT_NE(read->GetPointData()->GetTCoords(), nullptr);
  EXPECT_LE(LargestDifference(uv, read->GetPointData()->GetTCoords()), 1e-6);
  EXPECT_EQ(read->GetPointData()->GetTCoords()->GetComponent(5, 0), -1.0);
  EXPECT_EQ(uv->GetComponent(5, 0), -1.0) << "the data written from was changed";
}

// An OBJ file with materials comes back with the field array "MaterialNames" and the cell array
// "MaterialIds", and vtkOBJWriter then writes the faces material by material. Once a filter has
// dropped or converted the cell array (field data passes through filters), that crashed it; with
// the materials out of order it lost faces.
TEST_F(PointSetIOTest, ObjMaterials)
{
  const std::string header = "mtllib materials.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
                             "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nvt 1 0.5\n";
  WriteText(this->Path("materials.mtl"), "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
  WriteText(this->Path("in-order.obj"),
    header + "usemtl red\nf 1/1 2/2 3/3\nusemtl blue\nf 2/2 4/4 3/3\nf 2/2 5/5 4/4\n");
  WriteText(this->Path("out-of-order.obj"),
    header + "usemtl red\nf 1/1 2/2 3/3\nusemtl blue\nf 2/2 4/4 3/3\nusemtl red\nf 2/2 5/5 4/4\n");
  std::string error;
  for (const char* name : { "in-order.obj", "out-of-order.obj" })
  {
    SCOPED_TRACE(name);
    auto data = io::ReadPointSet(this->Path(name), error);
    ASSERT_NE(data, nullptr) << error;
    ASSERT_EQ(data->GetNumberOfPolys(), 3);
    ASSERT_NE(data->GetFieldData()->GetAbstractArray("MaterialNames"), nullptr)
      << "the reader no longer leaves the materials: this test needs another way to make them";
    ASSERT_NE(data->GetCellData()->GetArray("MaterialIds"), nullptr);

    // as read; without the material of each face; with it as vtkIdType
    auto dropped = vtkSmartPointer<vtkPolyData>::New();
    dropped->DeepCopy(data);
    dropped->GetCellData()->RemoveArray("MaterialIds");
    auto converted = vtkSmartPointer<vtkPolyData>::New();
    converted->DeepCopy(data);
    vtkNew<vtkIdTypeArray> ids;
    ids->DeepCopy(data->GetCellData()->GetArray("MaterialIds"));
    ids->SetName("MaterialIds");
    converted->GetCellData()->AddArray(ids);
    const std::pair<const char*, vtkPolyData*> cases[] = { { "as read", data },
      { "without MaterialIds", dropped }, { "with vtkIdType MaterialIds", converted } };
    for (const auto& [what, input] : cases)
    {
      SCOPED_TRACE(what);
      const std::string path = this->Path("written.obj");
      ASSERT_TRUE(io::WritePointSet(input, path, error)) << error;
      auto read = io::ReadPointSet(path, error);
      ASSERT_NE(read, nullptr) << error;
      ExpectSamePoints(data, read, 1e-6);
      ExpectSamePolygons(data, read);
    }
  }
}

TEST_F(PointSetIOTest, MalformedObjAndVtp)
{
  const std::string& d = this->Directory;
  EXPECT_TRUE(
    FailsWith(d, "a.obj", "v 0 0 0\nv 1 x 0\nf 1 2 1\n", "a.obj:2: 'x' is not a finite number"));
  EXPECT_TRUE(FailsWith(
    d, "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "a.obj:4: vertex index 9 out of range"));
  EXPECT_TRUE(FailsWith(d, "a.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", "a.obj:3: 'f' needs at least 3"));
  EXPECT_TRUE(FailsWith(d, "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/a 2 3\n",
    "a.obj:4: '1/a' is not a valid vertex reference"));
  EXPECT_TRUE(FailsWith(d, "a.obj", "v 0 0\n", "a.obj:1: wrong number of values for 'v'"));
  EXPECT_TRUE(FailsWith(d, "a.obj", "# nothing\n", "contains no points"));
  // a backslash continues a face, line or point statement only, as vtkOBJReader reads it: the
  // face after another statement's backslash line is a face, its texture index checked
  EXPECT_TRUE(FailsWith(d, "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a \\\nf 1/1 2/1 3/1\n",
    "a.obj:5: texture coordinate index 1 out of range"));
  EXPECT_TRUE(FailsWith(d, "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2 3//1\n",
    "the corners of a face must all give"));
  std::string joined;
  WriteText(
    this->Path("joined.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 \\\n 3\nf 2 4 3\n");
  const auto faces = io::ReadPointSet(this->Path("joined.obj"), joined);
  ASSERT_NE(faces, nullptr) << joined;
  EXPECT_EQ(faces->GetNumberOfPolys(), 2);

  auto mesh = MakeTriangleMesh(5);
  std::string error;
  ASSERT_TRUE(io::WritePointSet(mesh, this->Path("full.vtp"), error)) << error;
  const std::string full = ReadText(this->Path("full.vtp"));
  EXPECT_TRUE(FailsWith(d, "cut.vtp", full.substr(0, full.size() / 2), "cut.vtp"));
  EXPECT_TRUE(FailsWith(d, "cut.vtp", "<VTKFile type='PolyData'>", "cut.vtp"));
}

TEST_F(PointSetIOTest, RefusedWritesKeepTheExistingFile)
{
  const std::string path = this->Path("keep.ply");
  const std::string original = "precious\n";
  WriteText(path, original);
  std::string error;

  EXPECT_FALSE(io::WritePointSet(nullptr, path, error));
  EXPECT_NE(error.find("no data"), std::string::npos) << error;

  vtkNew<vtkPolyData> empty;
  EXPECT_FALSE(io::WritePointSet(empty, path, error));
  EXPECT_NE(error.find("no points"), std::string::npos) << error;

  auto cloud = MakePointCloud(10);
  cloud->GetPoints()->SetPoint(4, 0, std::nan(""), 0);
  EXPECT_FALSE(io::WritePointSet(cloud, path, error));
  EXPECT_NE(error.find("point 4"), std::string::npos) << error;
  EXPECT_EQ(ReadText(path), original);

  // into a directory that does not exist
  EXPECT_FALSE(io::WritePointSet(MakePointCloud(3), this->Path("no/such/dir/a.xyz"), error));
  EXPECT_NE(error.find("no/such/dir"), std::string::npos) << error;
  EXPECT_TRUE(this->OtherFiles("keep.ply").empty());
}

TEST_F(PointSetIOTest, ReplaceFileSafely)
{
  const std::string path = this->Path("file.txt");
  WriteText(path, "old\n");
  chmod(path.c_str(), 0640);
  std::string error;

  // a writer that fails half way: the old file stays, the temporary one goes
  std::string temporary;
  EXPECT_FALSE(io::ReplaceFileSafely(
    path,
    [&](const std::string& t, std::string& e) {
      temporary = t;
      WriteText(t, "half");
      e = "it broke";
      return false;
    },
    error));
  EXPECT_EQ(error, "it broke");
  EXPECT_EQ(ReadText(path), "old\n");
  EXPECT_FALSE(std::filesystem::exists(temporary));
  EXPECT_EQ(std::filesystem::path(temporary).parent_path(), std::filesystem::path(this->Directory));
  EXPECT_EQ(std::filesystem::path(temporary).extension(), ".txt");

  // a writer that succeeds: replaced, permissions kept
  EXPECT_TRUE(io::ReplaceFileSafely(
    path,
    [](const std::string& t, std::string&) {
      WriteText(t, "new\n");
      return true;
    },
    error))
    << error;
  EXPECT_EQ(ReadText(path), "new\n");
  struct stat info;
  ASSERT_EQ(stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0640u);
  EXPECT_TRUE(this->OtherFiles("file.txt").empty());

  // through a symbolic link: the link stays, its target is replaced
  std::filesystem::create_symlink(path, this->Path("link.txt"));
  EXPECT_TRUE(io::ReplaceFileSafely(
    this->Path("link.txt"),
    [](const std::string& t, std::string&) {
      WriteText(t, "newer\n");
      return true;
    },
    error))
    << error;
  EXPECT_TRUE(std::filesystem::is_symlink(this->Path("link.txt")));
  EXPECT_EQ(ReadText(path), "newer\n");

  // a directory in the way is not replaced
  std::filesystem::create_directory(this->Path("dir.xyz"));
  EXPECT_FALSE(io::WritePointSet(MakePointCloud(3), this->Path("dir.xyz"), error));
  EXPECT_TRUE(std::filesystem::is_directory(this->Path("dir.xyz")));
}

TEST_F(PointSetIOTest, VtpWhoseHeaderDeclaresMoreThanTheFileHolds)
{
  // VTK's reader allocates what the header declares: 36 billion points abort the process
  std::string error;
  auto cloud = WithPipelineArrays(MakePointCloud(50));
  vtkNew<vtkDoubleArray> residuals; // field data: its NumberOfTuples in the header
  residuals->SetName("LevelResiduals");
  residuals->InsertNextValue(0.5);
  residuals->InsertNextValue(0.25);
  cloud->GetFieldData()->AddArray(residuals);
  ASSERT_TRUE(io::WritePointSet(cloud, this->Path("ok.vtp"), error)) << error;
  const std::string good = ReadText(this->Path("ok.vtp"));
  ASSERT_NE(io::ReadPointSet(this->Path("ok.vtp"), error), nullptr) << error;
  const auto lying = [&good](const std::string& attribute, const std::string& value) {
    const auto at = good.find(attribute + "=\"");
    EXPECT_NE(at, std::string::npos) << attribute;
    const auto end = good.find('"', at + attribute.size() + 2);
    return good.substr(0, at) + attribute + "=\"" + value + good.substr(end);
  };
  EXPECT_TRUE(FailsWith(this->Directory, "points.vtp", lying("NumberOfPoints", "36000000000"),
    "declares NumberOfPoints=\"36000000000\""));
  EXPECT_TRUE(
    FailsWith(this->Directory, "negative.vtp", lying("NumberOfPoints", "-7"), "a negative count"));
  EXPECT_TRUE(FailsWith(this->Directory, "tuples.vtp", lying("NumberOfTuples", "999999999999"),
    "declares NumberOfTuples"));
  // a header that stays within what the file can hold is VTK's to judge, as before
  EXPECT_TRUE(FailsWith(this->Directory, "few.vtp", lying("NumberOfPoints", "60"), ""));
}
