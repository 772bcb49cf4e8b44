// OFF read: plain, with normals, colours (0 to 1 and 0 to 255) and texture coordinates, counts on
// the keyword's line, comments; broken files refused naming the file and the line.
#include "OffFile.h"
#include "ScanTestSupport.h"

#include <gtest/gtest.h>

namespace pointdetail::scan
{
namespace
{
using testing::ErrorOf;
using testing::TemporaryFolder;

TEST(OffFile, ReadsTheVerticesTheirAttributesAndTheFaces)
{
  TemporaryFolder folder;
  testing::WriteText(folder.File("square.off"),
    "# a unit square\nSTCNOFF\n4 2 0\n"
    "0 0 0  0 0 1  1 0 0 1  0 0\n"
    "1 0 0  0 0 1  0 1 0 1  1 0\n"
    "1 1 0  0 0 1  0 0 1 1  1 1\n"
    "0 1 0  0 0 1  1 1 1 1  0 1\n"
    "3 0 1 2\n3 0 2 3 # the second\n");
  const PointTable square = ReadOff(folder.File("square.off"));
  ASSERT_EQ(square.Size(), 4u);
  EXPECT_EQ(square.Positions[2], Vector3(1, 1, 0));
  const PointColumn* normals = square.Find("Normals");
  const PointColumn* colors = square.Find("Colors");
  const PointColumn* texture = square.Find("TextureCoordinates");
  ASSERT_TRUE(normals && colors && texture);
  EXPECT_EQ(normals->Value(3, 2), 1.0);
  ASSERT_EQ(colors->Components, 4);
  EXPECT_EQ(colors->Value(1, 1), 255.0); // (0 to 1 scaled)
  EXPECT_EQ(colors->Value(1, 0), 0.0);
  EXPECT_EQ(texture->Value(2, 0), 1.0);
  EXPECT_EQ(texture->Value(3, 1), 1.0);
  ASSERT_EQ(testing::AsVector(square.FaceOffsets), (std::vector<std::int64_t>{ 0, 3, 6 }));
  EXPECT_EQ(testing::AsVector(square.FaceIndices), (std::vector<std::int64_t>{ 0, 1, 2, 0, 2, 3 }));

  testing::WriteText(folder.File("points.off"), "COFF 2 0 0\n0 0 0 10 20 30\n1 2 3 40 50 60\n");
  const PointTable points = ReadOff(folder.File("points.off"));
  ASSERT_EQ(points.Size(), 2u);
  EXPECT_EQ(points.Positions[1], Vector3(1, 2, 3));
  EXPECT_EQ(points.Find("Colors")->Value(1, 2), 60.0); // (0 to 255 as they are)
  EXPECT_TRUE(points.FaceOffsets.empty());
}

TEST(OffFile, BrokenFilesAreRefusedNamingTheFile)
{
  TemporaryFolder folder;
  const auto refusal = [&](const std::string& text) {
    testing::WriteText(folder.File("bad.off"), text);
    return ErrorOf([&] { ReadOff(folder.File("bad.off")); });
  };
  const std::string good = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  for (std::size_t size = 0; size + 1 < good.size(); size += 3)
  {
    const std::string message = refusal(good.substr(0, size));
    EXPECT_NE(message.find("bad.off"), std::string::npos) << size << ": " << message;
  }
  EXPECT_NE(refusal("PLY\n").find("not an OFF file"), std::string::npos);
  EXPECT_NE(refusal("4OFF\n1 0 0\n0 0 0 1\n").find("is not read"), std::string::npos);
  EXPECT_NE(refusal("OFF BINARY\n").find("binary OFF"), std::string::npos);
  EXPECT_NE(refusal("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n").find("uses the vertex 7"),
    std::string::npos);
  EXPECT_NE(refusal("OFF\n1 0 0\n0 nan 0\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(refusal("OFF\n1 0 0\n0 0\n").find("2 values for a vertex of 3"), std::string::npos);
  EXPECT_NE(refusal("OFF\n99999999 0 0\n0 0 0\n").find("truncated"), std::string::npos);
  EXPECT_NE(
    refusal("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n").find("3 or more"), std::string::npos);
}

} // namespace
} // namespace pointdetail::scan
