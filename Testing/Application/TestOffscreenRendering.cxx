// Offscreen rendering: a private Xvfb when DISPLAY is unset, PNG screenshots in which the
// objects are visible, and errors instead of VTK's abort.
#include "OffscreenRendering.h"
#include "PointSetIO.h"
#include "XDisplay.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace pointdetail;
using render::RenderItem;
using render::Representation;

namespace
{

std::string SharedDataPath(const std::string& file)
{
  const char* dir = std::getenv("POINTDETAIL_SHARED_DATA_DIR");
  return std::string(dir ? dir : POINTDETAIL_SHARED_DATA_DIR) + "/" + file;
}

// n points on a sphere of radius 1 around (1, 2, 3), with a "Height" array (z - 3).
vtkSmartPointer<vtkPolyData> MakeSphereCloud(int n)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> height;
  height->SetName("Height");
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    points->InsertNextPoint(1 + r * std::cos(golden * i), 2 + r * std::sin(golden * i), 3 + z);
    height->InsertNextValue(static_cast<float>(z));
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->GetPointData()->AddArray(height);
  return data;
}

// A flat 2 x 1 sheet of points in the z = 0 plane: large seen along z, a line seen along x.
vtkSmartPointer<vtkPolyData> MakeSheet()
{
  vtkNew<vtkPoints> points;
  for (int j = 0; j <= 40; ++j)
  {
    for (int i = 0; i <= 80; ++i)
    {
      points->InsertNextPoint(i / 40.0, j / 40.0, 0.0);
    }
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  return data;
}

struct ImageSummary
{
  int Width = 0;
  int Height = 0;
  double CenterCovered = 0; // fraction of the middle third (each way) that is not background
  double Covered = 0;       // the same over the whole image
  int Bluish = 0;           // pixels clearly more blue than red, and the reverse
  int Reddish = 0;
};

ImageSummary Summarize(const std::string& path)
{
  ImageSummary summary;
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    return summary;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dimensions[3];
  image->GetDimensions(dimensions);
  summary.Width = dimensions[0];
  summary.Height = dimensions[1];
  const int components = image->GetNumberOfScalarComponents();
  long center = 0, centerCovered = 0, covered = 0;
  for (int y = 0; y < dimensions[1]; ++y)
  {
    for (int x = 0; x < dimensions[0]; ++x)
    {
      const auto* pixel = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
      const int r = pixel[0], g = components > 1 ? pixel[1] : r, b = components > 2 ? pixel[2] : r;
      const bool foreground = (255 - r) + (255 - g) + (255 - b) > 30; // white background
      const bool inCenter = 3 * x >= dimensions[0] && 3 * x < 2 * dimensions[0] &&
        3 * y >= dimensions[1] && 3 * y < 2 * dimensions[1];
      center += inCenter ? 1 : 0;
      centerCovered += inCenter && foreground ? 1 : 0;
      covered += foreground ? 1 : 0;
      summary.Bluish += foreground && b > r + 40 ? 1 : 0;
      summary.Reddish += foreground && r > b + 40 ? 1 : 0;
    }
  }
  summary.CenterCovered = center > 0 ? double(centerCovered) / center : 0;
  summary.Covered = double(covered) / (double(dimensions[0]) * dimensions[1]);
  return summary;
}

// Each test starts without DISPLAY, so that it exercises EnsureDisplay's own Xvfb.
class OffscreenRenderingTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const char* display = std::getenv("DISPLAY");
    this->SavedDisplay = display ? display : "";
    this->HadDisplay = display != nullptr;
    unsetenv("DISPLAY");
    std::string pattern =
      (std::filesystem::temp_directory_path() / "pointdetail-render-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    this->Directory = pattern;
  }
  void TearDown() override
  {
    std::filesystem::remove_all(this->Directory);
    if (this->HadDisplay)
    {
      setenv("DISPLAY", this->SavedDisplay.c_str(), 1);
    }
  }

  std::string Path(const std::string& name) const { return this->Directory + "/" + name; }

  void StartDisplay()
  {
    std::string error;
    ASSERT_TRUE(render::EnsureDisplay(error)) << error;
  }

  std::string Directory;
  std::string SavedDisplay;
  bool HadDisplay = false;
};

// Whether an X server accepts connections at `display` (EnsureDisplay only checks when DISPLAY
// is set).
bool Reachable(const std::string& display)
{
  setenv("DISPLAY", display.c_str(), 1);
  std::string error;
  const bool reachable = render::EnsureDisplay(error);
  unsetenv("DISPLAY");
  return reachable;
}

// Runs EnsureDisplay in a child process that then exits (or is killed), and returns whether
// the Xvfb it started went away with it.
// The process id of a child of `parent` whose command is `name`, 0 if none.
pid_t ChildNamed(pid_t parent, const std::string& name)
{
  for (const auto& entry : std::filesystem::directory_iterator("/proc"))
  {
    const std::string pid = entry.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos)
    {
      continue;
    }
    // /proc/<pid>/stat: "pid (comm) state ppid ..."
    std::string stat;
    std::getline(std::ifstream(entry.path() / "stat"), stat);
    const auto open = stat.find('(');
    const auto close = stat.rfind(')');
    if (open == std::string::npos || close == std::string::npos || close + 4 >= stat.size())
    {
      continue;
    }
    std::istringstream rest(stat.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent && stat.substr(open + 1, close - open - 1) == name)
    {
      return static_cast<pid_t>(std::stol(pid));
    }
  }
  return 0;
}

::testing::AssertionResult XvfbStopsWithItsProcess(bool killed)
{
  int channel[2];
  int goAhead[2]; // the child exits only once the parent has found its Xvfb
  if (pipe(channel) != 0 || pipe(goAhead) != 0)
  {
    return ::testing::AssertionFailure() << "pipe failed";
  }
  const pid_t child = fork();
  if (child == 0)
  {
    close(channel[0]);
    close(goAhead[1]);
    unsetenv("DISPLAY");
    std::string error;
    const bool ok = render::EnsureDisplay(error);
    const std::string message = ok ? std::string(std::getenv("DISPLAY")) : "error " + error;
    (void)!write(channel[1], message.data(), message.size());
    close(channel[1]);
    if (killed)
    {
      pause(); // until the parent kills us: no atexit handler runs
    }
    char unused;
    (void)!read(goAhead[0], &unused, 1); // returns at EOF, when the parent closes its end
    std::exit(ok ? 0 : 1);
  }
  close(channel[1]);
  close(goAhead[0]);
  std::string display;
  char buffer[256];
  ssize_t n;
  pollfd request{ channel[0], POLLIN, 0 };
  while (poll(&request, 1, 30000) > 0 && (n = read(channel[0], buffer, sizeof(buffer))) > 0)
  {
    display.append(buffer, static_cast<std::size_t>(n));
  }
  close(channel[0]);
  if (display.empty() || display[0] != ':')
  {
    close(goAhead[1]);
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    return ::testing::AssertionFailure() << "the child could not start Xvfb: " << display;
  }
  // The server's process (the child's Xvfb child): whether the display answers is not enough,
  // as another Xvfb (a test running beside this one) may take the freed display number.
  const pid_t server = ChildNamed(child, "Xvfb");
  if (server == 0)
  {
    close(goAhead[1]);
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    return ::testing::AssertionFailure()
      << "the child's Xvfb on " << display << " is not its child process";
  }
  close(goAhead[1]); // lets a child that exits by itself go on
  if (killed)
  {
    if (!Reachable(display))
    {
      kill(child, SIGKILL);
      waitpid(child, nullptr, 0);
      return ::testing::AssertionFailure()
        << "the child's Xvfb on " << display << " is not reachable";
    }
    kill(child, SIGKILL);
  }
  int status = 0;
  waitpid(child, &status, 0);
  auto running = [&]() {
    // a zombie waiting for a reaper has stopped
    std::string stat;
    std::getline(std::ifstream("/proc/" + std::to_string(server) + "/stat"), stat);
    const auto close = stat.rfind(')');
    return kill(server, 0) == 0 &&
      !(close != std::string::npos && close + 2 < stat.size() && stat[close + 2] == 'Z');
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (running() && std::chrono::steady_clock::now() < deadline)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // and give it time to remove its sockets, so the next test's Xvfb does not race with it
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  if (running())
  {
    return ::testing::AssertionFailure()
      << "Xvfb on " << display << " (process " << server << ") still runs";
  }
  return ::testing::AssertionSuccess() << "Xvfb on " << display << " stopped";
}

} // namespace

TEST_F(OffscreenRenderingTest, EnsureDisplayStartsXvfbWhenDisplayIsUnset)
{
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  std::string error;
  ASSERT_TRUE(render::EnsureDisplay(error)) << error;
  const char* display = std::getenv("DISPLAY");
  ASSERT_NE(display, nullptr);
  EXPECT_EQ(display[0], ':') << display;
  // with DISPLAY now set, a second call only checks the connection
  EXPECT_TRUE(render::EnsureDisplay(error)) << error;
  EXPECT_STREQ(std::getenv("DISPLAY"), display);
}

TEST_F(OffscreenRenderingTest, XvfbStopsWhenTheProgramExits)
{
  EXPECT_TRUE(XvfbStopsWithItsProcess(false));
}

TEST_F(OffscreenRenderingTest, XvfbStopsWhenTheProgramIsKilled)
{
  EXPECT_TRUE(XvfbStopsWithItsProcess(true));
}

TEST_F(OffscreenRenderingTest, MissingXvfbIsAClearError)
{
  const char* path = std::getenv("PATH");
  const std::string savedPath = path ? path : "";
  setenv("PATH", this->Directory.c_str(), 1); // an empty directory
  std::string error;
  const bool ok = render::EnsureDisplay(error);
  setenv("PATH", savedPath.c_str(), 1);
  EXPECT_FALSE(ok);
  EXPECT_NE(error.find("Xvfb is not installed"), std::string::npos) << error;
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
}

TEST_F(OffscreenRenderingTest, UnreachableDisplayIsAnErrorNotAnAbort)
{
  setenv("DISPLAY", ":4321", 1);
  std::string error;
  EXPECT_FALSE(render::EnsureDisplay(error));
  EXPECT_NE(error.find("DISPLAY=:4321"), std::string::npos) << error;

  auto cloud = MakeSphereCloud(100);
  RenderItem item;
  item.Data = cloud;
  EXPECT_FALSE(render::RenderToPNG({ item }, this->Path("a.png"), 64, 64, error));
  EXPECT_NE(error.find("DISPLAY=:4321"), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(this->Path("a.png")));

  unsetenv("DISPLAY");
  EXPECT_FALSE(render::RenderToPNG({ item }, this->Path("a.png"), 64, 64, error));
  EXPECT_NE(error.find("DISPLAY is not set"), std::string::npos) << error;
}

TEST_F(OffscreenRenderingTest, RealMeshAsSurface)
{
  this->StartDisplay();
  std::string error;
  auto spot = io::ReadPointSet(SharedDataPath("spot.obj"), error);
  ASSERT_NE(spot, nullptr) << error;
  RenderItem item;
  item.Data = spot;
  item.Color = { 0.8, 0.5, 0.3 };
  const std::string path = this->Path("spot.png");
  ASSERT_TRUE(render::RenderToPNG({ item }, path, 320, 240, error)) << error;
  const ImageSummary image = Summarize(path);
  EXPECT_EQ(image.Width, 320);
  EXPECT_EQ(image.Height, 240);
  EXPECT_GT(image.CenterCovered, 0.5);
  EXPECT_LT(image.Covered, 0.9) << "the camera should fit the model, not fill the frame";
}

TEST_F(OffscreenRenderingTest, PointCloudAsSplatsAndAsPoints)
{
  this->StartDisplay();
  auto cloud = MakeSphereCloud(3000);
  for (Representation style : { Representation::Splats, Representation::Points })
  {
    SCOPED_TRACE(style == Representation::Splats ? "splats" : "points");
    RenderItem item;
    item.Data = cloud;
    item.Style = style;
    item.Color = { 0.2, 0.3, 0.8 };
    item.PointSize = 5;
    const std::string path = this->Path("cloud.png");
    std::string error;
    ASSERT_TRUE(render::RenderToPNG({ item }, path, 200, 150, error)) << error;
    const ImageSummary image = Summarize(path);
    EXPECT_EQ(image.Width, 200);
    EXPECT_EQ(image.Height, 150);
    EXPECT_GT(image.CenterCovered, 0.4);
  }
}

TEST_F(OffscreenRenderingTest, ColoredByScalars)
{
  this->StartDisplay();
  auto cloud = MakeSphereCloud(3000);
  RenderItem item;
  item.Data = cloud;
  item.Style = Representation::Splats;
  item.ScalarArray = "Height";
  item.Map = render::ColorMap::CoolToWarm;
  // looking along y with z up: the top of the sphere is red, the bottom blue
  render::RenderView view;
  view.ViewDirection = std::array<double, 3>{ 0, 1, 0 };
  view.ViewUp = std::array<double, 3>{ 0, 0, 1 };
  const std::string path = this->Path("height.png");
  std::string error;
  ASSERT_TRUE(render::RenderToPNG({ item }, path, 200, 200, error, view)) << error;
  const ImageSummary image = Summarize(path);
  EXPECT_GT(image.Bluish, 1000);
  EXPECT_GT(image.Reddish, 1000);

  item.Map = render::ColorMap::Viridis;
  item.ScalarRange = std::array<double, 2>{ -2.0, 2.0 };
  EXPECT_TRUE(render::RenderToPNG({ item }, path, 100, 100, error, view)) << error;
}

TEST_F(OffscreenRenderingTest, ViewDirection)
{
  this->StartDisplay();
  auto sheet = MakeSheet();
  RenderItem item;
  item.Data = sheet;
  item.Style = Representation::Splats;
  item.Color = { 0.1, 0.1, 0.1 };
  std::string error;
  render::RenderView front, edgeOn;
  front.ViewDirection = std::array<double, 3>{ 0, 0, -1 };
  edgeOn.ViewDirection = std::array<double, 3>{ -1, 0, 0 };
  ASSERT_TRUE(render::RenderToPNG({ item }, this->Path("front.png"), 200, 200, error, front))
    << error;
  ASSERT_TRUE(render::RenderToPNG({ item }, this->Path("edge.png"), 200, 200, error, edgeOn))
    << error;
  const ImageSummary a = Summarize(this->Path("front.png"));
  const ImageSummary b = Summarize(this->Path("edge.png"));
  EXPECT_GT(a.Covered, 0.2);
  EXPECT_LT(b.Covered, 0.5 * a.Covered) << "seen edge-on, the sheet is a thin line";

  render::RenderView bad;
  bad.ViewDirection = std::array<double, 3>{ 0, 0, 0 };
  EXPECT_FALSE(render::RenderToPNG({ item }, this->Path("bad.png"), 50, 50, error, bad));
  EXPECT_NE(error.find("view direction"), std::string::npos) << error;
}

TEST_F(OffscreenRenderingTest, SeveralItemsWireframeAndTranslucency)
{
  this->StartDisplay();
  std::string error;
  auto spot = io::ReadPointSet(SharedDataPath("spot.obj"), error);
  ASSERT_NE(spot, nullptr) << error;
  RenderItem surface;
  surface.Data = spot;
  surface.Opacity = 0.5;
  RenderItem wire;
  wire.Data = spot;
  wire.Style = Representation::Wireframe;
  wire.Color = { 0, 0, 0 };
  RenderItem edges;
  edges.Data = spot;
  edges.Style = Representation::SurfaceWithEdges;
  for (const auto& items : std::vector<std::vector<RenderItem>>{ { surface, wire }, { edges } })
  {
    const std::string path = this->Path("several.png");
    ASSERT_TRUE(render::RenderToPNG(items, path, 160, 120, error)) << error;
    EXPECT_GT(Summarize(path).CenterCovered, 0.4);
  }
}

TEST_F(OffscreenRenderingTest, BadInputIsRefusedAndKeepsTheFile)
{
  this->StartDisplay();
  const std::string path = this->Path("keep.png");
  std::ofstream(path) << "old";
  auto cloud = MakeSphereCloud(50);
  RenderItem item;
  item.Data = cloud;
  std::string error;

  EXPECT_FALSE(render::RenderToPNG({}, path, 64, 64, error));
  EXPECT_NE(error.find("nothing to render"), std::string::npos) << error;
  EXPECT_FALSE(render::RenderToPNG({ RenderItem() }, path, 64, 64, error));
  EXPECT_NE(error.find("render item 0 has no data"), std::string::npos) << error;
  EXPECT_FALSE(render::RenderToPNG({ item }, path, 0, 64, error));
  EXPECT_NE(error.find("out of range"), std::string::npos) << error;

  RenderItem unknown = item;
  unknown.ScalarArray = "Nope";
  EXPECT_FALSE(render::RenderToPNG({ item, unknown }, path, 64, 64, error));
  EXPECT_NE(error.find("render item 1 has no point or cell array named 'Nope'"), std::string::npos)
    << error;
  RenderItem direct = item;
  direct.ScalarArray = "Height";
  direct.Map = render::ColorMap::Direct;
  EXPECT_FALSE(render::RenderToPNG({ direct }, path, 64, 64, error));
  EXPECT_NE(error.find("unsigned char"), std::string::npos) << error;

  std::ifstream in(path);
  std::stringstream contents;
  contents << in.rdbuf();
  EXPECT_EQ(contents.str(), "old");

  EXPECT_FALSE(render::RenderToPNG({ item }, this->Path("missing/dir/a.png"), 64, 64, error));
  EXPECT_NE(error.find("missing/dir"), std::string::npos) << error;

  // and a good render replaces the file
  ASSERT_TRUE(render::RenderToPNG({ item }, path, 64, 48, error)) << error;
  EXPECT_EQ(Summarize(path).Width, 64);
  EXPECT_EQ(Summarize(path).Height, 48);
}
