// PointDetail application support: an X server when there is none, and PNG screenshots.
#include "OffscreenRendering.h"

#include "PointSetIO.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <mutex>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace pointdetail::render
{
namespace
{

// Defined at the end of the file, after Xlib.h, whose macros (None, Bool, Status...) would
// clash with VTK's headers.
bool CheckXDisplay(const std::string& display, std::string& error);

// ---------------------------------------------------------------------------------------------
// The Xvfb servers this process started

std::mutex ServerMutex;
// with the process that started each: a forked child inherits this list and its atexit
// handler, and must not stop its parent's servers
std::vector<std::pair<pid_t, pid_t>> Servers; // (server, owner)

void StopServers()
{
  std::vector<pid_t> servers;
  {
    std::lock_guard<std::mutex> lock(ServerMutex);
    for (const auto& [server, owner] : Servers)
    {
      if (owner == getpid())
      {
        servers.push_back(server);
      }
    }
    Servers.clear();
  }
  for (pid_t pid : servers)
  {
    kill(pid, SIGTERM);
  }
  for (pid_t pid : servers)
  {
    // Xvfb shuts down quickly on SIGTERM; do not hang the exit if it does not
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    while (waitpid(pid, nullptr, WNOHANG) == 0)
    {
      if (std::chrono::steady_clock::now() > deadline)
      {
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
}

std::string FindOnPath(const std::string& program)
{
  const char* path = std::getenv("PATH");
  std::string directories = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= directories.size())
  {
    const auto colon = directories.find(':', start);
    const std::size_t stop = colon == std::string::npos ? directories.size() : colon;
    std::string directory = directories.substr(start, stop - start);
    if (directory.empty())
    {
      directory = ".";
    }
    const std::string candidate = directory + "/" + program;
    struct stat info;
    if (stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
      access(candidate.c_str(), X_OK) == 0)
    {
      return candidate;
    }
    start = stop + 1;
  }
  return {};
}

// Moves a descriptor to 10 or above, so that the child's dup2 onto 0..3 cannot clobber it.
int MoveHigh(int fd)
{
  if (fd < 0 || fd >= 10)
  {
    return fd;
  }
  const int high = fcntl(fd, F_DUPFD_CLOEXEC, 10);
  close(fd);
  return high;
}

std::string LogTail(int logFd)
{
  char buffer[4096];
  struct stat info;
  if (fstat(logFd, &info) != 0)
  {
    return {};
  }
  const off_t size = info.st_size;
  const off_t start = size > static_cast<off_t>(sizeof(buffer)) ? size - sizeof(buffer) : 0;
  const ssize_t n = pread(logFd, buffer, sizeof(buffer), start);
  std::string text = n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string();
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text;
}

// ---------------------------------------------------------------------------------------------
// VTK's errors into a string (as in PointSetIO.cxx); warnings are dropped, not printed

void CollectVtkMessage(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* messages = static_cast<std::string*>(clientData);
  const char* text = static_cast<const char*>(callData);
  if (!messages || !text)
  {
    return;
  }
  std::string message(text);
  const auto start = message.find("): ");
  if (start != std::string::npos)
  {
    message = message.substr(start + 3);
  }
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
  {
    message.pop_back();
  }
  if (!message.empty())
  {
    *messages += (messages->empty() ? "" : "; ") + message;
  }
}

vtkSmartPointer<vtkCallbackCommand> CatchMessages(
  std::initializer_list<vtkObject*> objects, std::string& messages)
{
  auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
  callback->SetCallback(CollectVtkMessage);
  callback->SetClientData(&messages);
  auto ignore = vtkSmartPointer<vtkCallbackCommand>::New(); // no client data: drops the text
  ignore->SetCallback(CollectVtkMessage);
  for (vtkObject* object : objects)
  {
    object->AddObserver(vtkCommand::ErrorEvent, callback);
    object->AddObserver(vtkCommand::WarningEvent, ignore);
  }
  return callback;
}

// ---------------------------------------------------------------------------------------------
// Rendering pieces

// Opaque round splats shaded like spheres lit from the viewer (the default is a translucent
// Gaussian blob, nearly invisible on white).
const char* const SplatShader = "//VTK::Color::Impl\n"
                                "  float radius2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
                                "  if (radius2 > 1.0) { discard; }\n"
                                "  float facing = sqrt(1.0 - radius2);\n"
                                "  ambientColor *= facing;\n"
                                "  diffuseColor *= 0.35 + 0.65 * facing;\n";

vtkSmartPointer<vtkColorTransferFunction> MakeColorMap(ColorMap map, double low, double high)
{
  auto colors = vtkSmartPointer<vtkColorTransferFunction>::New();
  auto at = [low, high](double t) { return low + t * (high - low); };
  switch (map)
  {
    case ColorMap::CoolToWarm:
      // Moreland's diverging map: the end colours, interpolated through white
      colors->SetColorSpaceToDiverging();
      colors->AddRGBPoint(at(0.0), 0.230, 0.299, 0.754);
      colors->AddRGBPoint(at(1.0), 0.706, 0.016, 0.150);
      break;
    case ColorMap::Viridis:
      colors->SetColorSpaceToRGB();
      colors->AddRGBPoint(at(0.00), 0.267, 0.005, 0.329);
      colors->AddRGBPoint(at(0.25), 0.229, 0.322, 0.546);
      colors->AddRGBPoint(at(0.50), 0.128, 0.567, 0.551);
      colors->AddRGBPoint(at(0.75), 0.369, 0.789, 0.383);
      colors->AddRGBPoint(at(1.00), 0.993, 0.906, 0.144);
      break;
    case ColorMap::Grayscale:
      colors->SetColorSpaceToRGB();
      colors->AddRGBPoint(at(0.0), 0.0, 0.0, 0.0);
      colors->AddRGBPoint(at(1.0), 1.0, 1.0, 1.0);
      break;
    case ColorMap::Rainbow:
    case ColorMap::Direct:
      colors->SetColorSpaceToHSV();
      colors->HSVWrapOff();
      colors->AddHSVPoint(at(0.0), 0.667, 1.0, 1.0);
      colors->AddHSVPoint(at(1.0), 0.0, 1.0, 1.0);
      break;
  }
  return colors;
}

bool IsDirectColorArray(vtkDataArray* array)
{
  return vtkUnsignedCharArray::SafeDownCast(array) &&
    (array->GetNumberOfComponents() == 3 || array->GetNumberOfComponents() == 4);
}

// Checks an item and finds its scalar array (nullptr when it is drawn in its solid colour).
bool CheckItem(const RenderItem& item, std::size_t index, vtkDataArray*& scalars, bool& onCells,
  std::string& error)
{
  const std::string which = "render item " + std::to_string(index);
  scalars = nullptr;
  onCells = false;
  if (!item.Data)
  {
    error = which + " has no data";
    return false;
  }
  if (item.Data->GetNumberOfPoints() == 0)
  {
    error = which + " has no points";
    return false;
  }
  if (!(item.Opacity >= 0.0 && item.Opacity <= 1.0))
  {
    error = which + ": the opacity must be in [0, 1]";
    return false;
  }
  if (item.ScalarArray.empty())
  {
    return true;
  }
  scalars = item.Data->GetPointData()->GetArray(item.ScalarArray.c_str());
  if (!scalars)
  {
    scalars = item.Data->GetCellData()->GetArray(item.ScalarArray.c_str());
    onCells = scalars != nullptr;
  }
  if (!scalars)
  {
    error = which + " has no point or cell array named '" + item.ScalarArray + "'";
    return false;
  }
  if (onCells && item.Style == Representation::Splats)
  {
    error = which + ": splats can only be coloured by a point array, '" + item.ScalarArray +
      "' is a cell array";
    return false;
  }
  if (item.Map == ColorMap::Direct && !IsDirectColorArray(scalars))
  {
    error = which + ": direct colours need an unsigned char array of 3 or 4 components, '" +
      item.ScalarArray + "' is not one";
    return false;
  }
  if (item.ScalarComponent >= scalars->GetNumberOfComponents() || item.ScalarComponent < -1)
  {
    error = which + ": array '" + item.ScalarArray + "' has no component " +
      std::to_string(item.ScalarComponent);
    return false;
  }
  return true;
}

// Sets up the mapper's colouring by `scalars`, or none.
void SetUpColors(
  vtkPolyDataMapper* mapper, const RenderItem& item, vtkDataArray* scalars, bool onCells)
{
  if (!scalars)
  {
    mapper->ScalarVisibilityOff();
    return;
  }
  mapper->ScalarVisibilityOn();
  if (onCells)
  {
    mapper->SetScalarModeToUseCellFieldData();
  }
  else
  {
    mapper->SetScalarModeToUsePointFieldData();
  }
  mapper->SelectColorArray(item.ScalarArray.c_str());
  if (item.Map == ColorMap::Direct)
  {
    mapper->SetColorModeToDirectScalars();
    return;
  }
  const int component = scalars->GetNumberOfComponents() == 1 ? 0 : item.ScalarComponent;
  double range[2];
  if (item.ScalarRange)
  {
    range[0] = (*item.ScalarRange)[0];
    range[1] = (*item.ScalarRange)[1];
  }
  else
  {
    scalars->GetRange(range, component);
  }
  if (!(range[1] > range[0]))
  {
    // a constant array still needs an interval to map
    const double pad = std::max(1e-6, std::abs(range[0]) * 1e-6);
    range[0] -= pad;
    range[1] = range[0] + 2 * pad;
  }
  auto colors = MakeColorMap(item.Map, range[0], range[1]);
  if (component < 0)
  {
    colors->SetVectorModeToMagnitude();
  }
  else
  {
    colors->SetVectorModeToComponent();
    colors->SetVectorComponent(component);
  }
  mapper->SetColorModeToMapScalars();
  mapper->SetLookupTable(colors);
  mapper->UseLookupTableScalarRangeOn();
}

vtkSmartPointer<vtkActor> MakeActor(const RenderItem& item, vtkDataArray* scalars, bool onCells)
{
  vtkPolyData* data = item.Data;
  auto actor = vtkSmartPointer<vtkActor>::New();
  vtkProperty* property = actor->GetProperty();
  property->SetColor(item.Color[0], item.Color[1], item.Color[2]);
  property->SetOpacity(item.Opacity);

  if (item.Style == Representation::Splats)
  {
    double radius = item.SplatRadius;
    if (!(radius > 0.0))
    {
      // about the spacing of points spread over a surface as large as the bounding box
      const double diagonal = std::sqrt(data->GetLength2());
      radius = diagonal > 0.0
        ? 0.6 * diagonal / std::sqrt(static_cast<double>(data->GetNumberOfPoints()))
        : 0.01;
    }
    vtkNew<vtkPointGaussianMapper> mapper;
    mapper->SetInputData(data);
    mapper->SetScaleFactor(radius);
    mapper->EmissiveOff();
    mapper->SetSplatShaderCode(SplatShader);
    SetUpColors(mapper, item, scalars, onCells);
    actor->SetMapper(mapper);
    return actor;
  }

  auto input = vtkSmartPointer<vtkPolyData>::New();
  input->ShallowCopy(data);
  const bool hasFaces = data->GetNumberOfPolys() + data->GetNumberOfStrips() > 0;
  if (item.Style == Representation::Points)
  {
    io::AddVertexCellsIfNone(input);
  }
  else if (hasFaces && !data->GetPointData()->GetNormals())
  {
    // smooth shading needs point normals; the point arrays pass through for colouring
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(input);
    normals->SplittingOff();
    normals->ComputeCellNormalsOff();
    normals->Update();
    input = normals->GetOutput();
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(input);
  SetUpColors(mapper, item, scalars, onCells);
  actor->SetMapper(mapper);
  switch (item.Style)
  {
    case Representation::Points:
      property->SetRepresentationToPoints();
      property->SetPointSize(static_cast<float>(item.PointSize));
      property->RenderPointsAsSpheresOn();
      break;
    case Representation::Wireframe:
      property->SetRepresentationToWireframe();
      property->SetLineWidth(static_cast<float>(item.LineWidth));
      break;
    case Representation::SurfaceWithEdges:
      property->SetRepresentationToSurface();
      property->EdgeVisibilityOn();
      property->SetEdgeColor(0.25, 0.25, 0.25);
      property->SetLineWidth(static_cast<float>(item.LineWidth));
      break;
    case Representation::Surface:
    case Representation::Splats:
      property->SetRepresentationToSurface();
      break;
  }
  return actor;
}

bool Normalize(const std::array<double, 3>& v, std::array<double, 3>& unit)
{
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return false;
  }
  unit = { v[0] / length, v[1] / length, v[2] / length };
  return true;
}

bool SetUpCamera(vtkRenderer* renderer, const RenderView& view, std::string& error)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  if (view.ViewDirection)
  {
    std::array<double, 3> direction;
    if (!Normalize(*view.ViewDirection, direction))
    {
      error = "the view direction must be a non-zero finite vector";
      return false;
    }
    std::array<double, 3> up = std::abs(direction[1]) > 0.99 ? std::array<double, 3>{ 0, 0, 1 }
                                                             : std::array<double, 3>{ 0, 1, 0 };
    if (view.ViewUp)
    {
      std::array<double, 3> given;
      const double along = Normalize(*view.ViewUp, given)
        ? given[0] * direction[0] + given[1] * direction[1] + given[2] * direction[2]
        : 1.0;
      if (std::abs(along) > 0.999)
      {
        error = "the view up vector must be non-zero and not along the view direction";
        return false;
      }
      up = given;
    }
    double bounds[6];
    renderer->ComputeVisiblePropBounds(bounds);
    const double center[3] = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
      (bounds[4] + bounds[5]) / 2 };
    camera->SetFocalPoint(center);
    camera->SetPosition(
      center[0] - direction[0], center[1] - direction[1], center[2] - direction[2]);
    camera->SetViewUp(up.data());
    camera->OrthogonalizeViewUp();
  }
  else if (view.ViewUp)
  {
    std::array<double, 3> up;
    if (!Normalize(*view.ViewUp, up) || std::abs(up[2]) > 0.999)
    {
      error = "the view up vector must be non-zero and not along the view direction";
      return false;
    }
    camera->SetViewUp(up.data());
  }
  renderer->ResetCamera();
  renderer->ResetCameraClippingRange();
  return true;
}

} // namespace

// -----------------------------------------------------------------------------------------------

bool EnsureDisplay(std::string& error)
{
  error.clear();
  std::lock_guard<std::mutex> lock(ServerMutex);
  const char* current = std::getenv("DISPLAY");
  if (current && *current)
  {
    if (!CheckXDisplay(current, error))
    {
      error += " (unset DISPLAY to let PointDetail start its own Xvfb)";
      return false;
    }
    return true;
  }

  const std::string xvfb = FindOnPath("Xvfb");
  if (xvfb.empty())
  {
    error = "no X display: DISPLAY is not set and Xvfb is not installed (not found on PATH); "
            "install Xvfb (Debian package 'xvfb') or run under an X server";
    return false;
  }

  // Xvfb writes the display number it picked to this pipe once it accepts connections
  int displayPipe[2];
  if (pipe2(displayPipe, O_CLOEXEC) != 0)
  {
    error = std::string("cannot start Xvfb: pipe: ") + std::strerror(errno);
    return false;
  }
  displayPipe[0] = MoveHigh(displayPipe[0]);
  displayPipe[1] = MoveHigh(displayPipe[1]);
  // Xvfb's own messages go to an unlinked temporary file, quoted if it fails
  char logName[] = "/tmp/pointdetail-xvfb-XXXXXX";
  int logFd = MoveHigh(mkostemp(logName, O_CLOEXEC));
  if (logFd >= 0)
  {
    unlink(logName);
  }
  const int nullFd = MoveHigh(open("/dev/null", O_RDWR | O_CLOEXEC));
  auto closeAll = [&]() {
    for (int fd : { displayPipe[0], displayPipe[1], logFd, nullFd })
    {
      if (fd >= 0)
      {
        close(fd);
      }
    }
  };
  if (displayPipe[0] < 0 || displayPipe[1] < 0 || nullFd < 0)
  {
    error = std::string("cannot start Xvfb: ") + std::strerror(errno);
    closeAll();
    return false;
  }

  // everything the child needs is prepared here: after fork it only makes system calls
  const int childDisplayFd = 3;
  const std::string fdText = std::to_string(childDisplayFd);
  const char* arguments[] = { "Xvfb", "-displayfd", fdText.c_str(), "-screen", "0", "1280x1024x24",
    "-nolisten", "tcp", "-noreset", nullptr };
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0)
  {
    error = std::string("cannot start Xvfb: fork: ") + std::strerror(errno);
    closeAll();
    return false;
  }
  if (pid == 0)
  {
    // stop with us even when we die without running atexit handlers
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent)
    {
      _exit(127);
    }
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    for (int signalNumber : { SIGTERM, SIGINT, SIGHUP, SIGPIPE })
    {
      std::signal(signalNumber, SIG_DFL);
    }
    dup2(nullFd, 0);
    dup2(nullFd, 1);
    dup2(logFd >= 0 ? logFd : nullFd, 2);
    dup2(displayPipe[1], childDisplayFd);
    fcntl(childDisplayFd, F_SETFD, 0);
    // the server must not hold our other descriptors (pipes a caller waits on, sockets) open
    if (close_range(childDisplayFd + 1, ~0U, 0) != 0)
    {
      for (int fd = childDisplayFd + 1; fd < 4096; ++fd)
      {
        close(fd);
      }
    }
    execv(xvfb.c_str(), const_cast<char* const*>(arguments));
    _exit(127);
  }
  close(displayPipe[1]);
  displayPipe[1] = -1;

  std::string number;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  bool timedOut = false;
  while (number.find('\n') == std::string::npos)
  {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now())
                        .count();
    if (left <= 0)
    {
      timedOut = true;
      break;
    }
    pollfd request{ displayPipe[0], POLLIN, 0 };
    const int ready = poll(&request, 1, static_cast<int>(left));
    if (ready < 0 && errno == EINTR)
    {
      continue;
    }
    if (ready <= 0)
    {
      timedOut = ready == 0;
      break;
    }
    char buffer[32];
    const ssize_t n = read(displayPipe[0], buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n <= 0)
    {
      break; // Xvfb exited (or could not be run) without naming a display
    }
    number.append(buffer, static_cast<std::size_t>(n));
  }
  while (!number.empty() && (number.back() == '\n' || number.back() == '\r'))
  {
    number.pop_back();
  }
  const bool valid = !number.empty() &&
    std::all_of(number.begin(), number.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!valid)
  {
    kill(pid, SIGKILL); // it failed already: no clean shutdown to wait for
    int status = 0;
    waitpid(pid, &status, 0);
    const std::string log = logFd >= 0 ? LogTail(logFd) : std::string();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127 && log.empty())
    {
      error = "cannot run " + xvfb;
    }
    else
    {
      error = "Xvfb (" + xvfb + ") did not start" +
        std::string(timedOut ? " within 30 seconds" : "") +
        (log.empty() ? std::string() : ": " + log);
    }
    closeAll();
    return false;
  }
  closeAll();

  static bool exitHandlerInstalled = false;
  if (!exitHandlerInstalled)
  {
    std::atexit(StopServers);
    exitHandlerInstalled = true;
  }
  const std::string display = ":" + number;
  if (!CheckXDisplay(display, error))
  {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    error = "Xvfb started on " + display + ", but: " + error;
    return false;
  }
  Servers.emplace_back(pid, parent);
  setenv("DISPLAY", display.c_str(), 1);
  return true;
}

bool RenderToPNG(const std::vector<RenderItem>& items, const std::string& path, int width,
  int height, std::string& error, const RenderView& view)
{
  error.clear();
  const std::string failed = "cannot render '" + path + "': ";
  if (items.empty())
  {
    error = failed + "nothing to render";
    return false;
  }
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
  {
    error = failed + "the image size " + std::to_string(width) + " x " + std::to_string(height) +
      " is out of range (1 to 16384 pixels each way)";
    return false;
  }
  std::vector<vtkDataArray*> scalars(items.size());
  std::vector<bool> onCells(items.size());
  bool translucent = false;
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    bool cells = false;
    if (!CheckItem(items[i], i, scalars[i], cells, error))
    {
      error = failed + error;
      return false;
    }
    onCells[i] = cells;
    translucent |= items[i].Opacity < 1.0;
  }
  // VTK aborts the program when it cannot reach the X server: check first
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    error = failed +
      "no X display: DISPLAY is not set (call EnsureDisplay() first, or run "
      "under xvfb-run)";
    return false;
  }
  if (!CheckXDisplay(display, error))
  {
    error = failed + error;
    return false;
  }

  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  if (!window)
  {
    error = failed + "VTK has no OpenGL render window (VTK::RenderingOpenGL2 not initialised)";
    return false;
  }
  vtkNew<vtkRenderer> renderer;
  std::string messages;
  auto catcher = CatchMessages({ window.Get(), renderer.Get() }, messages);
  renderer->SetBackground(view.Background[0], view.Background[1], view.Background[2]);
  renderer->UseFXAAOn();
  if (translucent)
  {
    renderer->UseDepthPeelingOn();
    renderer->SetMaximumNumberOfPeels(20);
    renderer->SetOcclusionRatio(0.0);
    window->AlphaBitPlanesOn();
  }
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    renderer->AddActor(MakeActor(items[i], scalars[i], onCells[i]));
  }
  if (!SetUpCamera(renderer, view, error))
  {
    error = failed + error;
    return false;
  }
  window->Render();

  vtkNew<vtkWindowToImageFilter> capture;
  auto captureCatcher = CatchMessages({ capture.Get() }, messages);
  capture->SetInput(window);
  capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  capture->Update();
  vtkImageData* image = capture->GetOutput();
  int dimensions[3];
  image->GetDimensions(dimensions);
  if (!messages.empty() || dimensions[0] != width || dimensions[1] != height)
  {
    error = failed +
      (messages.empty() ? "the image read from the window is " + std::to_string(dimensions[0]) +
            " x " + std::to_string(dimensions[1]) + " pixels"
                        : messages);
    return false;
  }

  return io::ReplaceFileSafely(
    path,
    [&](const std::string& temporaryPath, std::string& writeError) {
      std::string writeMessages;
      vtkNew<vtkPNGWriter> writer;
      auto writerCatcher = CatchMessages({ writer.Get() }, writeMessages);
      writer->SetInputData(image);
      writer->SetFileName(temporaryPath.c_str());
      writer->Write();
      // libpng does not always report a short write: read the header back
      vtkNew<vtkPNGReader> reader;
      auto readerCatcher = CatchMessages({ reader.Get() }, writeMessages);
      int written[3] = { 0, 0, 0 };
      if (writeMessages.empty() && writer->GetErrorCode() == 0 &&
        reader->CanReadFile(temporaryPath.c_str()))
      {
        reader->SetFileName(temporaryPath.c_str());
        reader->Update();
        reader->GetOutput()->GetDimensions(written);
      }
      if (!writeMessages.empty() || written[0] != width || written[1] != height)
      {
        writeError = "cannot write '" + path + "'" +
          (writeMessages.empty() ? std::string(": the file written is incomplete")
                                 : ": " + writeMessages);
        return false;
      }
      return true;
    },
    error);
}

} // namespace pointdetail::render

// Last: Xlib's macros must not reach the code above.
#include <X11/Xlib.h>

namespace pointdetail::render
{
namespace
{

bool CheckXDisplay(const std::string& display, std::string& error)
{
  ::Display* connection = XOpenDisplay(display.c_str());
  if (!connection)
  {
    error = "cannot connect to the X server at DISPLAY=" + display;
    return false;
  }
  int opcode = 0, event = 0, errorBase = 0;
  const bool hasGlx = XQueryExtension(connection, "GLX", &opcode, &event, &errorBase);
  XCloseDisplay(connection);
  if (!hasGlx)
  {
    error = "the X server at DISPLAY=" + display + " has no GLX extension, which VTK needs";
    return false;
  }
  return true;
}

} // namespace
} // namespace pointdetail::render
