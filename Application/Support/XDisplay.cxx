// PointDetail application support: an X display for offscreen rendering (see XDisplay.h).
#include "XDisplay.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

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

// Forks and runs Xvfb (`xvfb`) writing its display number to `displayFd`, its messages to
// `logFd` (or nowhere when -1), reading nothing; it receives SIGTERM when `parent`'s thread
// dies. The child's pid, or -1 (errno set) when fork fails.
pid_t StartXvfb(const std::string& xvfb, int displayFd, int logFd, int nullFd, pid_t parent)
{
  // everything the child needs is prepared here: after fork it only makes system calls
  const int childDisplayFd = 3;
  const std::string fdText = std::to_string(childDisplayFd);
  const char* arguments[] = { "Xvfb", "-displayfd", fdText.c_str(), "-screen", "0", "1280x1024x24",
    "-nolisten", "tcp", "-noreset", nullptr };
  const pid_t pid = fork();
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
    dup2(displayFd, childDisplayFd);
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
  return pid;
}

// The display number Xvfb writes (one line) to `fd`, waited for up to 30 seconds; empty when
// it exits without one or the time runs out (then `timedOut`).
std::string ReadDisplayNumber(int fd, bool& timedOut)
{
  std::string number;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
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
    pollfd request{ fd, POLLIN, 0 };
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
    const ssize_t n = read(fd, buffer, sizeof(buffer));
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
  return number;
}

} // namespace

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

  const pid_t parent = getpid();
  const pid_t pid = StartXvfb(xvfb, displayPipe[1], logFd, nullFd, parent);
  if (pid < 0)
  {
    error = std::string("cannot start Xvfb: fork: ") + std::strerror(errno);
    closeAll();
    return false;
  }
  close(displayPipe[1]);
  displayPipe[1] = -1;

  bool timedOut = false;
  const std::string number = ReadDisplayNumber(displayPipe[0], timedOut);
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

} // namespace pointdetail::render

// Last: Xlib's macros must not reach the code above.
#include <X11/Xlib.h>

namespace pointdetail::render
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

} // namespace pointdetail::render
