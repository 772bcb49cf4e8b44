// PLY read in bulk: every vertex property by its name and type, colours, normals and faces, in
// ascii and both binary byte orders; broken files refused.
#include "ByteOrder.h"
#include "PlyFile.h"
#include "ScanTestSupport.h"

#include <gtest/gtest.h>

#include <cstring>

namespace pointdetail::scan
{
namespace
{
using testing::ErrorOf;
using testing::TemporaryFolder;

const char* Header =
  "ply\nformat %s 1.0\ncomment made by the test\nelement vertex 4\n"
  "property double x\nproperty double y\nproperty double z\nproperty float nx\n"
  "property float ny\nproperty float nz\nproperty uchar red\nproperty uchar green\n"
  "property uchar blue\nproperty ushort intensity\nproperty float quality\n"
  "element face 2\nproperty list uchar int vertex_indices\nproperty uchar flags\n"
  "end_header\n";

std::string HeaderOf(const char* format)
{
  char text[1024];
  std::snprintf(text, sizeof(text), Header, format);
  return text;
}

template <typename T>
void Put(std::string& out, T value, bool big)
{
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big)
    std::reverse(bytes, bytes + sizeof(T));
  out.append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

std::string Binary(bool big)
{
  std::string data = HeaderOf(big ? "binary_big_endian" : "binary_little_endian");
  for (int i = 0; i < 4; ++i)
  {
    Put<double>(data, 500000.125 + i, big);
    Put<double>(data, 0.5 * i, big);
    Put<double>(data, -1.0 * i, big);
    for (int c = 0; c < 3; ++c)
      Put<float>(data, c == 2 ? 1.0f : 0.0f, big);
    for (int c = 0; c < 3; ++c)
      Put<std::uint8_t>(data, static_cast<std::uint8_t>(10 * i + c), big);
    Put<std::uint16_t>(data, static_cast<std::uint16_t>(1000 + i), big);
    Put<float>(data, 0.25f * i, big);
  }
  for (int f = 0; f < 2; ++f)
  {
    Put<std::uint8_t>(data, 3, big);
    for (int v : { 0, 1 + f, 2 + f })
      Put<std::int32_t>(data, v, big);
    Put<std::uint8_t>(data, 7, big);
  }
  return data;
}

std::string Ascii()
{
  std::string data = HeaderOf("ascii");
  for (int i = 0; i < 4; ++i)
  {
    char line[256];
    std::snprintf(line, sizeof(line), "%.3f %g %g 0 0 1 %d %d %d %d %g\n", 500000.125 + i, 0.5 * i,
      -1.0 * i, 10 * i, 10 * i + 1, 10 * i + 2, 1000 + i, 0.25 * i);
    data += line;
  }
  data += "3 0 1 2 7\n3 0 2 3 7\n";
  return data;
}

void ExpectTheSquare(const PointTable& table)
{
  ASSERT_EQ(table.Size(), 4u);
  EXPECT_EQ(table.Positions[3], Vector3(500003.125, 1.5, -3.0)) << "double coordinates kept";
  ASSERT_TRUE(table.Find("Normals"));
  EXPECT_EQ(table.Find("Normals")->Value(2, 2), 1.0);
  ASSERT_TRUE(table.Find("Colors"));
  EXPECT_EQ(table.Find("Colors")->Value(3, 2), 32);
  ASSERT_TRUE(table.Find("intensity"));
  EXPECT_EQ(table.Find("intensity")->Type, ValueType::UInt16);
  EXPECT_EQ(table.Find("intensity")->Value(2), 1002);
  ASSERT_TRUE(table.Find("quality"));
  EXPECT_EQ(table.Find("quality")->Value(3), 0.75);
  ASSERT_EQ(testing::AsVector(table.FaceOffsets), (std::vector<std::int64_t>{ 0, 3, 6 }));
  EXPECT_EQ(testing::AsVector(table.FaceIndices), (std::vector<std::int64_t>{ 0, 1, 2, 0, 2, 3 }));
}

TEST(PlyFile, EveryEncodingReadsEveryProperty)
{
  TemporaryFolder folder;
  testing::WriteText(folder.File("little.ply"), Binary(false));
  testing::WriteText(folder.File("big.ply"), Binary(true));
  testing::WriteText(folder.File("ascii.ply"), Ascii());
  for (const char* name : { "little.ply", "big.ply", "ascii.ply" })
  {
    SCOPED_TRACE(name);
    ExpectTheSquare(ReadPly(folder.File(name)));
    ExpectTheSquare(ReadPly(folder.File(name), {}, ScanPiece{ 1, 2 })); // (a mesh: whole)
    const PlyLayout layout = ReadPlyLayout(folder.File(name));
    EXPECT_EQ(layout.Binary, std::string(name) != "ascii.ply");
    EXPECT_EQ(layout.Vertices, 4u);
    EXPECT_EQ(layout.Faces, ReadPly(folder.File(name)).FaceOffsets.size() - 1);
  }
}

TEST(PlyFile, AFileOfManyChunksIsReadWholeAndThenItsFaces)
{
  // 300,000 vertices of 14 bytes: the readers' chunks of a megabyte, split over the threads,
  // the last one short; the faces after them read on from where the vertices end
  const int n = 300000;
  TemporaryFolder folder;
  for (bool big : { false, true })
  {
    SCOPED_TRACE(big ? "big endian" : "little endian");
    std::string data = std::string("ply\nformat ") +
      (big ? "binary_big_endian" : "binary_little_endian") + " 1.0\nelement vertex " +
      std::to_string(n) +
      "\nproperty float x\nproperty float y\nproperty float z\nproperty ushort intensity\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    for (int i = 0; i < n; ++i)
    {
      Put<float>(data, static_cast<float>(i), big);
      Put<float>(data, 0.5f * static_cast<float>(i), big);
      Put<float>(data, -static_cast<float>(i), big);
      Put<std::uint16_t>(data, static_cast<std::uint16_t>(i * 7), big);
    }
    Put<std::uint8_t>(data, 3, big);
    for (int v : { n - 1, 0, n / 2 })
      Put<std::int32_t>(data, v, big);
    testing::WriteText(folder.File("many.ply"), data);
    const PointTable table = ReadPly(folder.File("many.ply"));
    ASSERT_EQ(table.Size(), static_cast<std::size_t>(n));
    // a piece of a cloud with faces after it is still the mesh's: read whole
    EXPECT_EQ(ReadPly(folder.File("many.ply"), {}, ScanPiece{ 2, 3 }).Size(), table.Size());
    const PointColumn* intensity = table.Find("intensity");
    ASSERT_TRUE(intensity);
    int wrong = 0;
    for (int i = 0; i < n; ++i)
    {
      const double x = static_cast<double>(i);
      wrong += table.Positions[static_cast<std::size_t>(i)] != Vector3(x, 0.5 * x, -x) ||
        intensity->Value(static_cast<std::size_t>(i)) != static_cast<std::uint16_t>(i * 7);
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(testing::AsVector(table.FaceIndices), (std::vector<std::int64_t>{ n - 1, 0, n / 2 }));
  }
}

TEST(PlyFile, BrokenFilesAreRefusedNamingTheFile)
{
  TemporaryFolder folder;
  const std::string good = Binary(false);
  for (std::size_t size = 0; size < good.size(); size += 7)
  {
    testing::WriteText(folder.File("cut.ply"), good.substr(0, size));
    const std::string message = ErrorOf([&] { ReadPly(folder.File("cut.ply")); });
    ASSERT_NE(message.find("cut.ply"), std::string::npos)
      << "cut at " << size << ": '" << message << "'";
  }
  const auto refusal = [&](const std::string& text) {
    testing::WriteText(folder.File("bad.ply"), text);
    return ErrorOf([&] { ReadPly(folder.File("bad.ply")); });
  };
  std::string outOfRange = Ascii();
  outOfRange.replace(outOfRange.find("3 0 2 3 7"), 9, "3 0 2 9 7");
  EXPECT_NE(refusal(outOfRange).find("uses the vertex 9"), std::string::npos);
  EXPECT_NE(refusal("plx\n").find("does not start with 'ply'"), std::string::npos);
  EXPECT_NE(refusal("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                    "y\nend_header\n1 2\n")
              .find("no x, y and z"),
    std::string::npos);
  EXPECT_NE(refusal("ply\nformat ascii 1.0\nelement vertex 99999999\nproperty float x\nproperty "
                    "float y\nproperty float z\nend_header\n1 2 3\n")
              .find("truncated"),
    std::string::npos);
  EXPECT_NE(refusal("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                    "y\nproperty float z\nproperty list uchar int q\nend_header\n1 2 3 1 0\n")
              .find("is a list"),
    std::string::npos);
  EXPECT_NE(refusal("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                    "y\nproperty float z\nend_header\n1 2\n")
              .find("2 values for a vertex of 3"),
    std::string::npos);
  EXPECT_NE(refusal("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                    "y\nproperty float z\nend\n")
              .find("not a line of a PLY header"),
    std::string::npos);
  // a binary element that reads no bytes would be walked forever, and faces beyond the file's
  // bytes would be allocated for: both are refused before any record is read
  const std::string vertex = "element vertex 1\nproperty float x\nproperty float y\nproperty "
                             "float z\n";
  EXPECT_NE(refusal("ply\nformat binary_little_endian 1.0\n" + vertex +
              "element nothing 80000000000000\nend_header\n" + std::string(12, '\0'))
              .find("element 'nothing' has no properties"),
    std::string::npos);
  EXPECT_NE(refusal("ply\nformat binary_little_endian 1.0\n" + vertex +
              "element face 80000000000000\nproperty list uchar int vertex_indices\n"
              "end_header\n" +
              std::string(13, '\0'))
              .find("truncated"),
    std::string::npos);
}

} // namespace
} // namespace pointdetail::scan
