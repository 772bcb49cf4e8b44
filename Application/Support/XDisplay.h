// PointDetail application support: an X display for offscreen rendering.
//
// This VTK renders through GLX only, so even an offscreen render window needs an X server: the
// user's (DISPLAY), or a private Xvfb started for this process and stopped with it.
#pragma once

#include <string>

namespace pointdetail::render
{

/// Makes sure this process can open an X display.
///
/// With DISPLAY set, checks that the X server there accepts a connection (and fails with a
/// message if not, rather than overriding the user's choice). With DISPLAY unset or empty,
/// starts `Xvfb -displayfd <fd> -screen 0 1280x1024x24 -nolisten tcp -noreset` (found on PATH),
/// which picks a free display number itself, and sets DISPLAY for this process (-noreset: the
/// server would otherwise reset, and briefly refuse connections, each time its last client
/// leaves). That Xvfb is stopped
/// when the program exits normally (atexit), and receives SIGTERM when the calling thread dies
/// otherwise (crash, kill); so call this from the main thread. Fails with a clear message when
/// Xvfb is not installed or does not start.
bool EnsureDisplay(std::string& error);

/// Whether the X server at `display` accepts a connection and has GLX; false with a message if
/// not (VTK would abort the program instead).
bool CheckXDisplay(const std::string& display, std::string& error);

} // namespace pointdetail::render
