// LAS: every point format round trips, an edit changes only the coordinates of the records it
// moves, the Extra Bytes descriptors name their fields, LAZ and broken files are refused.
#include "ByteOrder.h"
#include "Error.h"
#include "LasFile.h"
#include "ScanTestSupport.h"

#include <gtest/gtest.h>

#include <cstring>

namespace pointdetail::scan
{
namespace
{
using testing::ErrorOf;
using testing::ExpectSameColumn;
using testing::FileBytes;
using testing::SyntheticScan;
using testing::TemporaryFolder;

TEST(LasFile, EveryPointFormatRoundTrips)
{
  TemporaryFolder folder;
  const PointTable table = SyntheticScan(1000);
  for (int format : { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10 })
  {
    SCOPED_TRACE("format " + std::to_string(format));
    LasWriteOptions options;
    options.PointFormat = format;
    options.Resolution = 0.001;
    const std::string path = folder.File("f" + std::to_string(format) + ".las");
    WriteLas(table, path, options);
    const PointTable back = ReadLas(path);
    ASSERT_EQ(back.Size(), table.Size());
    for (std::size_t i = 0; i < table.Size(); ++i)
    {
      ASSERT_LE((back.Positions[i] - table.Positions[i]).cwiseAbs().maxCoeff(), 0.0005 + 1e-9);
    }
    for (const char* name : { "Intensity", "ReturnNumber", "NumberOfReturns", "PointSourceId" })
    {
      ExpectSameColumn(table, back, name);
    }
    // classes beyond 31 need formats 6 to 10; the synthetic ones are below 20
    ExpectSameColumn(table, back, "Classification");
    const bool time = format != 0 && format != 2;
    const bool color =
      format == 2 || format == 3 || format == 5 || format == 7 || format == 8 || format == 10;
    EXPECT_EQ(back.Find("GPSTime") != nullptr, time);
    EXPECT_EQ(back.Find("Colors") != nullptr, color);
    EXPECT_EQ(back.Find("NearInfrared") != nullptr, format == 8 || format == 10);
    EXPECT_EQ(
      back.Find("WaveformPacketSize") != nullptr, format == 4 || format == 5 || format >= 9);
    EXPECT_EQ(back.Find("ScanAngle") != nullptr, format >= 6);
    if (time)
    {
      ExpectSameColumn(table, back, "GPSTime");
    }
    if (color)
    {
      ExpectSameColumn(table, back, "Colors");
    }
    if (format < 6)
    {
      ExpectSameColumn(table, back, "ScanAngleRank");
    }
    const std::vector<std::uint8_t> bytes = FileBytes(path);
    EXPECT_EQ(bytes[25],
      format >= 6     ? 4
        : format >= 4 ? 3
                      : 2)
      << "the version of format " << format;
  }
}

TEST(LasFile, AFileOfManyChunksIsReadWhole)
{
  // 100,000 records of 34 bytes: the reader's chunks of a megabyte, split over the threads, the
  // last one short
  TemporaryFolder folder;
  const PointTable table = SyntheticScan(100000);
  LasWriteOptions options;
  options.PointFormat = 3;
  options.Resolution = 0.001;
  WriteLas(table, folder.File("many.las"), options);
  const PointTable back = ReadLas(folder.File("many.las"));
  ASSERT_EQ(back.Size(), table.Size());
  int wrong = 0;
  for (std::size_t i = 0; i < table.Size(); ++i)
    wrong += (back.Positions[i] - table.Positions[i]).cwiseAbs().maxCoeff() > 0.0005 + 1e-9;
  EXPECT_EQ(wrong, 0);
  for (const char* name : { "Intensity", "GPSTime", "Colors", "Classification" })
    ExpectSameColumn(table, back, name);
}

TEST(LasFile, AnEditChangesOnlyTheCoordinatesOfTheRecordsItMoves)
{
  TemporaryFolder folder;
  LasWriteOptions options;
  options.PointFormat = 3;
  WriteLas(SyntheticScan(5000), folder.File("scan.las"), options);
  PointTable table = ReadLas(folder.File("scan.las"));
  // an edit: points near one corner move up by 12 cm
  std::vector<bool> moved(table.Size(), false);
  for (std::size_t i = 0; i < table.Size(); ++i)
  {
    if (table.Positions[i].x() < 500005.0)
    {
      table.Positions[i].z() += 0.12;
      moved[i] = true;
    }
  }
  WriteLas(table, folder.File("edited.las"));
  const std::vector<std::uint8_t> before = FileBytes(folder.File("scan.las"));
  const std::vector<std::uint8_t> after = FileBytes(folder.File("edited.las"));
  ASSERT_EQ(before.size(), after.size());
  const std::size_t offset = LoadLittle<std::uint32_t>(&before[96]);
  const std::size_t length = LoadLittle<std::uint16_t>(&before[105]);
  ASSERT_EQ(offset, LoadLittle<std::uint32_t>(&after[96]));
  std::size_t movedCount = 0;
  for (std::size_t i = 0; i < table.Size(); ++i)
  {
    const std::uint8_t* a = &before[offset + i * length];
    const std::uint8_t* b = &after[offset + i * length];
    ASSERT_EQ(std::memcmp(a + 12, b + 12, length - 12), 0)
      << "record " << i << " beyond its coordinates";
    if (moved[i])
    {
      ++movedCount;
      EXPECT_EQ(std::memcmp(a, b, 8), 0) << "record " << i << ": x and y did not move";
      EXPECT_EQ(LoadLittle<std::int32_t>(b + 8) - LoadLittle<std::int32_t>(a + 8),
        std::llround(0.12 / LoadLittle<double>(&before[147])));
    }
    else
    {
      ASSERT_EQ(std::memcmp(a, b, 12), 0) << "record " << i << " moved";
    }
  }
  EXPECT_GT(movedCount, 500u);
}

// A LAS 1.4 file of format 6 written here from the specification's tables, not by the writer:
// two points, 7 extra bytes (an int16 "Height", a uint32 "Echo" and a byte with no descriptor),
// an Extra Bytes VLR and one EVLR.
std::vector<std::uint8_t> HandMadeLas14()
{
  std::vector<std::uint8_t> file(375, 0);
  std::memcpy(&file[0], "LASF", 4);
  file[24] = 1;
  file[25] = 4;
  StoreLittle<std::uint16_t>(&file[94], 375);
  const std::size_t vlrLength = 2 * 192;
  StoreLittle<std::uint32_t>(&file[96], static_cast<std::uint32_t>(375 + 54 + vlrLength));
  StoreLittle<std::uint32_t>(&file[100], 1);
  file[104] = 6;
  StoreLittle<std::uint16_t>(&file[105], 30 + 7);
  for (int c = 0; c < 3; ++c)
  {
    StoreLittle<double>(&file[131 + 8 * c], 0.01);
    StoreLittle<double>(&file[155 + 8 * c], 1000.0 * (c + 1));
  }
  StoreLittle<std::uint64_t>(&file[247], 2);
  // the VLR: its header, then two descriptors
  std::vector<std::uint8_t> vlr(54 + vlrLength, 0);
  std::memcpy(&vlr[2], "LASF_Spec", 9);
  StoreLittle<std::uint16_t>(&vlr[18], 4);
  StoreLittle<std::uint16_t>(&vlr[20], static_cast<std::uint16_t>(vlrLength));
  vlr[54 + 2] = 4; // short
  std::memcpy(&vlr[54 + 4], "Height", 6);
  vlr[54 + 192 + 2] = 5; // unsigned long
  std::memcpy(&vlr[54 + 192 + 4], "Echo", 4);
  file.insert(file.end(), vlr.begin(), vlr.end());
  for (int p = 0; p < 2; ++p)
  {
    std::vector<std::uint8_t> record(37, 0);
    StoreLittle<std::int32_t>(&record[0], 100 + p);
    StoreLittle<std::int32_t>(&record[4], 200 + p);
    StoreLittle<std::int32_t>(&record[8], -300 - p);
    StoreLittle<std::uint16_t>(&record[12], static_cast<std::uint16_t>(4000 + p));
    record[14] = static_cast<std::uint8_t>((p + 1) | (2 << 4)); // return p+1 of 2
    record[15] = 0x80 | 0x04 | (2 << 4);            // edge of flight line, withheld, channel 2
    record[16] = static_cast<std::uint8_t>(40 + p); // a class only formats 6+ hold
    StoreLittle<std::int16_t>(&record[18], static_cast<std::int16_t>(-15000 + p));
    StoreLittle<double>(&record[22], 12345.5 + p);
    StoreLittle<std::int16_t>(&record[30], static_cast<std::int16_t>(-7 - p));
    StoreLittle<std::uint32_t>(&record[32], 70000u + p);
    record[36] = static_cast<std::uint8_t>(0xA0 + p);
    file.insert(file.end(), record.begin(), record.end());
  }
  StoreLittle<std::uint64_t>(&file[235], file.size());
  StoreLittle<std::uint32_t>(&file[243], 1);
  std::vector<std::uint8_t> evlr(60 + 5, 0);
  std::memcpy(&evlr[2], "SomeUser", 8);
  StoreLittle<std::uint16_t>(&evlr[18], 77);
  StoreLittle<std::uint64_t>(&evlr[20], 5);
  std::memcpy(&evlr[60], "hello", 5);
  file.insert(file.end(), evlr.begin(), evlr.end());
  return file;
}

TEST(LasFile, ReadsAHandMadeLas14WithExtraBytesAndKeepsItsRecords)
{
  TemporaryFolder folder;
  const std::vector<std::uint8_t> bytes = HandMadeLas14();
  testing::WriteBytes(folder.File("hand.las"), bytes);
  const PointTable table = ReadLas(folder.File("hand.las"));
  ASSERT_EQ(table.Size(), 2u);
  EXPECT_NEAR(table.Positions[1].x(), 101 * 0.01 + 1000.0, 1e-9);
  EXPECT_NEAR(table.Positions[1].z(), -301 * 0.01 + 3000.0, 1e-9);
  EXPECT_EQ(table.Find("ReturnNumber")->Value(1), 2);
  EXPECT_EQ(table.Find("NumberOfReturns")->Value(0), 2);
  EXPECT_EQ(table.Find("Withheld")->Value(0), 1);
  EXPECT_EQ(table.Find("KeyPoint")->Value(0), 0);
  EXPECT_EQ(table.Find("ScannerChannel")->Value(0), 2);
  EXPECT_EQ(table.Find("EdgeOfFlightLine")->Value(0), 1);
  EXPECT_EQ(table.Find("Classification")->Value(1), 41);
  EXPECT_EQ(table.Find("ScanAngle")->Value(1), -14999);
  EXPECT_EQ(table.Find("GPSTime")->Value(1), 12346.5);
  ASSERT_TRUE(table.Find("Height"));
  EXPECT_EQ(table.Find("Height")->Type, ValueType::Int16);
  EXPECT_EQ(table.Find("Height")->Value(1), -8);
  ASSERT_TRUE(table.Find("Echo"));
  EXPECT_EQ(table.Find("Echo")->Value(1), 70001);
  ASSERT_TRUE(table.Find("LASExtraBytes"));
  EXPECT_EQ(table.Find("LASExtraBytes")->Value(1), 0xA1);
  ASSERT_EQ(table.Metadata.at("LASExtendedVariableLengthRecords").size(), 65u);

  // written back unchanged: the records and the EVLR are the same bytes
  WriteLas(table, folder.File("back.las"));
  const std::vector<std::uint8_t> back = FileBytes(folder.File("back.las"));
  ASSERT_EQ(back.size(), bytes.size());
  EXPECT_TRUE(std::equal(bytes.begin() + 375, bytes.end(), back.begin() + 375))
    << "VLRs, records or EVLRs differ";
  EXPECT_EQ(LoadLittle<std::uint64_t>(&back[235]), LoadLittle<std::uint64_t>(&bytes[235]));
}

TEST(LasFile, EightBitColoursStoredAsTheyAreReadAsThemselves)
{
  TemporaryFolder folder;
  PointTable table = SyntheticScan(50);
  // a writer that stores 0-255 in the 16-bit fields
  PointColumn& wide = table.AddColumn("Colors16", ValueType::UInt16, 3);
  for (std::size_t i = 0; i < table.Size(); ++i)
    for (int c = 0; c < 3; ++c)
      wide.SetValue(i, c, table.Find("Colors")->Value(i, c));
  LasWriteOptions options;
  options.PointFormat = 2;
  WriteLas(table, folder.File("eight.las"), options);
  const PointTable back = ReadLas(folder.File("eight.las"));
  ExpectSameColumn(table, back, "Colors");
  ExpectSameColumn(table, back, "Colors16");
}

TEST(LasFile, AChangedEightBitColourIsWrittenWidened)
{
  TemporaryFolder folder;
  LasWriteOptions options;
  options.PointFormat = 2;
  WriteLas(SyntheticScan(20), folder.File("a.las"), options);
  PointTable table = ReadLas(folder.File("a.las"));
  table.Find("Colors")->SetValue(3, 1, 17);
  WriteLas(table, folder.File("b.las"));
  const PointTable back = ReadLas(folder.File("b.las"));
  EXPECT_EQ(back.Find("Colors16")->Value(3, 1), 17 * 257);
  EXPECT_EQ(back.Find("Colors")->Value(3, 1), 17);
  EXPECT_EQ(back.Find("Colors16")->Value(3, 0), table.Find("Colors16")->Value(3, 0));
}

TEST(LasFile, LazIsRefusedWithHowToConvertIt)
{
  TemporaryFolder folder;
  std::vector<std::uint8_t> bytes = HandMadeLas14();
  bytes[104] |= 0x80; // the compressed flag LASzip sets
  testing::WriteBytes(folder.File("packed.las"), bytes);
  const std::string message = ErrorOf([&] { ReadLas(folder.File("packed.las")); });
  EXPECT_NE(message.find("LAZ"), std::string::npos) << message;
  EXPECT_NE(message.find("laszip"), std::string::npos) << message;
  EXPECT_NE(message.find("packed.las"), std::string::npos) << message;
}

TEST(LasFile, EveryTruncationIsRefusedNamingTheFile)
{
  TemporaryFolder folder;
  const std::vector<std::uint8_t> bytes = HandMadeLas14();
  for (std::size_t size = 0; size < bytes.size(); ++size)
  {
    testing::WriteBytes(
      folder.File("cut.las"), std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + size));
    const std::string message = ErrorOf([&] { ReadLas(folder.File("cut.las")); });
    ASSERT_NE(message.find("cut.las"), std::string::npos)
      << "cut at " << size << ": '" << message << "'";
  }
}

TEST(LasFile, MalformedHeadersAreRefusedWithWhatIsWrong)
{
  TemporaryFolder folder;
  const auto refusal = [&](const std::function<void(std::vector<std::uint8_t>&)>& spoil) {
    std::vector<std::uint8_t> bytes = HandMadeLas14();
    spoil(bytes);
    testing::WriteBytes(folder.File("bad.las"), bytes);
    return ErrorOf([&] { ReadLas(folder.File("bad.las")); });
  };
  EXPECT_NE(refusal([](auto& b) { b[0] = 'X'; }).find("LASF"), std::string::npos);
  EXPECT_NE(refusal([](auto& b) { b[25] = 9; }).find("version 1.9"), std::string::npos);
  EXPECT_NE(refusal([](auto& b) { b[104] = 11; }).find("format 11"), std::string::npos);
  EXPECT_NE(refusal([](auto& b) { StoreLittle<std::uint16_t>(&b[105], 20); }).find("shorter"),
    std::string::npos);
  EXPECT_NE(
    refusal([](auto& b) { StoreLittle<double>(&b[131], 0.0); }).find("scale"), std::string::npos);
  EXPECT_NE(refusal([](auto& b) { StoreLittle<std::uint64_t>(&b[247], 1000); }).find("truncated"),
    std::string::npos);
  EXPECT_NE(refusal([](auto& b) {
    StoreLittle<std::uint32_t>(&b[100], 3);
  }).find("variable-length record 2"),
    std::string::npos);
  EXPECT_NE(
    refusal([](auto& b) { StoreLittle<std::uint32_t>(&b[96], 100); }).find("inside the header"),
    std::string::npos);
}

TEST(LasFile, TheDefaultResolutionKeepsSmallModelsExact)
{
  TemporaryFolder folder;
  PointTable table;
  table.Positions = { Vector3(-0.0923, 0.1323, 0.0182), Vector3(0.061, 0.187, 0.058) };
  WriteLas(table, folder.File("small.las"));
  const PointTable back = ReadLas(folder.File("small.las"));
  for (std::size_t i = 0; i < 2; ++i)
  {
    EXPECT_LE((back.Positions[i] - table.Positions[i]).cwiseAbs().maxCoeff(), 1e-8);
  }
  EXPECT_EQ(back.Find("ReturnNumber")->Value(0), 1) << "a point without returns is its own first";
}

} // namespace
} // namespace pointdetail::scan
