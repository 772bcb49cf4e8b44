// OBJ read: vertices (with colours), normals and texture coordinates by the faces' corners
// (positive and negative indices), other statements skipped; broken files refused naming the
// file and the line.
#include "ObjFile.h"
#include "ScanTestSupport.h"

#include <gtest/gtest.h>

namespace pointdetail::scan
{
namespace
{
using testing::ErrorOf;
using testing::TemporaryFolder;

TEST(ObjFile, ReadsTheVerticesTheCornersAttributesAndTheFaces)
{
  TemporaryFolder folder;
  testing::WriteText(folder.File("square.obj"),
    "# a unit square\nmtllib none.mtl\no square\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nvn 0 0 -1\n"
    "usemtl x\ns off\nf 1/1/1 2/2/1 3/3/1\nf -4/-4/-1 -2/-2/-1 -1/-1/-1\nl 1 2\n");
  const PointTable square = ReadObj(folder.File("square.obj"));
  ASSERT_EQ(square.Size(), 4u);
  EXPECT_EQ(square.Positions[3], Vector3(0, 1, 0));
  ASSERT_EQ(testing::AsVector(square.FaceOffsets), (std::vector<std::int64_t>{ 0, 3, 6 }));
  EXPECT_EQ(testing::AsVector(square.FaceIndices), (std::vector<std::int64_t>{ 0, 1, 2, 0, 2, 3 }));
  const PointColumn* normals = square.Find("Normals");
  const PointColumn* texture = square.Find("TextureCoordinates");
  ASSERT_TRUE(normals && texture);
  EXPECT_EQ(normals->Value(0, 2), 1.0);  // (its first corner's)
  EXPECT_EQ(normals->Value(3, 2), -1.0); // (only the second face gives vertex 4 one)
  EXPECT_EQ(texture->Value(2, 0), 1.0);
  EXPECT_EQ(texture->Value(3, 1), 1.0);
  EXPECT_EQ(square.Find("Colors"), nullptr);

  testing::WriteText(
    folder.File("points.obj"), "v 0 0 0 1 0 0\nv 1 2 3 0 0.5 1\n"); // (x y z r g b)
  const PointTable points = ReadObj(folder.File("points.obj"));
  ASSERT_EQ(points.Size(), 2u);
  EXPECT_EQ(points.Positions[1], Vector3(1, 2, 3));
  ASSERT_NE(points.Find("Colors"), nullptr);
  EXPECT_EQ(points.Find("Colors")->Value(0, 0), 255.0);
  EXPECT_EQ(points.Find("Colors")->Value(1, 1), 128.0);
  EXPECT_TRUE(points.FaceOffsets.empty());
}

TEST(ObjFile, BrokenFilesAreRefusedNamingTheFile)
{
  TemporaryFolder folder;
  const auto refusal = [&](const std::string& text) {
    testing::WriteText(folder.File("bad.obj"), text);
    return ErrorOf([&] { ReadObj(folder.File("bad.obj")); });
  };
  const std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\n";
  EXPECT_NE(refusal(square + "f 1 2 4\n").find("bad.obj:4: the vertex 4 is not among the 3"),
    std::string::npos);
  EXPECT_NE(refusal(square + "f 1 2 -4\n").find("not among"), std::string::npos);
  EXPECT_NE(refusal(square + "f 1 2 0\n").find("not an index of vertex"), std::string::npos);
  EXPECT_NE(refusal(square + "f 1/5 2 3\n").find("texture coordinate 5"), std::string::npos);
  EXPECT_NE(refusal(square + "f 1 2\n").find("3 or more"), std::string::npos);
  EXPECT_NE(refusal("v 0 0\n").find("'v' with 2 values"), std::string::npos);
  EXPECT_NE(refusal("v 0 inf 0\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(refusal("vn 0 x 1\n").find("bad.obj:1:"), std::string::npos);
}

} // namespace
} // namespace pointdetail::scan
