// The editor's document on a scan (the bunny's LAS of ../shared/data/scans): an edit saved as
// LAS gives back every untouched point's record to the byte and the moved ones' with new X, Y,
// Z only; after a paste, every point's fields are those of a point of the scan and the header's
// records are the scan's.
#include "EditorDocument.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace
{
using pointdetail::editor::EditorDocument;

std::string ScanPath()
{
  const char* data = std::getenv("POINTDETAIL_SHARED_DATA_DIR");
  return std::string(data ? data : "") + "/scans/bunny.las";
}

// A LAS file's header, its variable-length records and its point records.
struct LasRecords
{
  std::string Header;
  std::string Vlrs;
  std::vector<std::string> Records;

  // the same version, point format, record length, scale and offset
  bool SameLayout(const LasRecords& other) const
  {
    return this->Header.substr(24, 2) == other.Header.substr(24, 2) &&
      this->Header.substr(104, 3) == other.Header.substr(104, 3) &&
      this->Header.substr(131, 48) == other.Header.substr(131, 48);
  }
};

LasRecords ReadRecords(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{ std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>() };
  LasRecords las;
  if (bytes.size() < 227) // (LAS 1.2's header)
  {
    return las;
  }
  std::uint32_t offset = 0, count = 0;
  std::uint16_t headerSize = 0, length = 0;
  std::memcpy(&headerSize, bytes.data() + 94, 2);
  std::memcpy(&offset, bytes.data() + 96, 4);
  std::memcpy(&length, bytes.data() + 105, 2);
  std::memcpy(&count, bytes.data() + 107, 4); // (the legacy count: the bunny is LAS 1.2)
  las.Header = bytes.substr(0, headerSize);
  las.Vlrs = bytes.substr(headerSize, offset - headerSize);
  for (std::uint32_t i = 0; i < count && offset + (i + 1) * length <= bytes.size(); ++i)
  {
    las.Records.push_back(bytes.substr(offset + i * length, length));
  }
  return las;
}

class EditorScans : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->Folder = std::filesystem::temp_directory_path() /
      ("pointdetail-editor-scans-" +
        std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(this->Folder);
  }
  void TearDown() override { std::filesystem::remove_all(this->Folder); }
  std::filesystem::path Folder;
};

TEST_F(EditorScans, AnEditSavedAsLasKeepsEveryUntouchedRecord)
{
  EditorDocument document;
  std::string error;
  ASSERT_TRUE(document.Open(ScanPath(), error)) << error;
  ASSERT_TRUE(document.SelectPatch({ -0.0275, 0.1002, 0.0435 }, 0.03, error)) << error;
  ASSERT_TRUE(document.BuildBaseSurface(4, error)) << error;
  const auto handles = document.HandlePositions(0);
  const int k = static_cast<int>(handles.size() / 2);
  auto to = handles[static_cast<std::size_t>(k)];
  to[1] += 0.01;
  document.BeginDrag();
  document.DragHandle(0, k, to);
  document.EndDrag();
  const std::string saved = (this->Folder / "edited.las").string();
  ASSERT_TRUE(document.Save(saved, error)) << error;

  const LasRecords before = ReadRecords(ScanPath()), after = ReadRecords(saved);
  ASSERT_EQ(after.Records.size(), before.Records.size());
  EXPECT_EQ(after.Vlrs, before.Vlrs) << "the VLRs changed";
  EXPECT_TRUE(after.SameLayout(before)) << "the version, format, scale or offset changed";
  // the moved points are patch points, and there are some
  std::set<vtkIdType> inPatch;
  vtkDataArray* ids = document.Patch()->GetPointData()->GetArray("OriginalIds");
  ASSERT_NE(ids, nullptr);
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    inPatch.insert(static_cast<vtkIdType>(ids->GetTuple1(i)));
  std::size_t moved = 0;
  for (std::size_t i = 0; i < before.Records.size(); ++i)
  {
    ASSERT_EQ(after.Records[i].substr(12), before.Records[i].substr(12)) << "record " << i;
    if (after.Records[i] != before.Records[i])
    {
      ++moved;
      ASSERT_EQ(inPatch.count(static_cast<vtkIdType>(i)), 1u) << "point " << i << " moved";
    }
  }
  EXPECT_GT(moved, 10u);
}

TEST_F(EditorScans, APastedScanKeepsItsFieldsAndHeader)
{
  EditorDocument host, source;
  std::string error;
  ASSERT_TRUE(host.Open(ScanPath(), error)) << error;
  ASSERT_TRUE(source.Open(ScanPath(), error)) << error;
  ASSERT_TRUE(host.SelectPatch({ -0.0275, 0.1002, 0.0435 }, 0.035, error)) << error;
  ASSERT_TRUE(host.BuildBaseSurface(4, error)) << error;
  ASSERT_TRUE(source.SelectPatch({ -0.0275, 0.1002, 0.0435 }, 0.012, error)) << error;
  double at[3];
  host.EditedPatch()->GetPoint(0, at);
  const vtkIdType before = host.EditedModel()->GetNumberOfPoints();
  ASSERT_TRUE(host.Paste(source, { at[0], at[1], at[2] }, 0.0, 1.0, error)) << error;
  ASSERT_NE(host.EditedModel()->GetNumberOfPoints(), before);
  const std::string saved = (this->Folder / "pasted.las").string();
  ASSERT_TRUE(host.Save(saved, error)) << error;

  const LasRecords scan = ReadRecords(ScanPath()), pasted = ReadRecords(saved);
  ASSERT_EQ(
    pasted.Records.size(), static_cast<std::size_t>(host.EditedModel()->GetNumberOfPoints()));
  EXPECT_EQ(pasted.Vlrs, scan.Vlrs) << "the VLRs changed";
  EXPECT_TRUE(pasted.SameLayout(scan)) << "the version, format, scale or offset changed";
  // the same record length: the same point format; every point's fields a scan point's
  std::set<std::string> fields;
  for (const std::string& record : scan.Records)
    fields.insert(record.substr(12));
  std::size_t foreign = 0;
  for (const std::string& record : pasted.Records)
    foreign += fields.count(record.substr(12)) == 0;
  EXPECT_EQ(foreign, 0u) << "points whose fields no scan point has";
}

} // namespace
