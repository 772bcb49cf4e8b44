// pointdetail: the PointDetail command-line tool.
//
//   pointdetail run                 the whole pipeline on the default model
//   pointdetail <stage> --help      one stage on files (select, parameterize, fit, ...)
#include "CommandLineArguments.h"
#include "CommandSupport.h"
#include "Commands.h"
#include "ConciseOutputWindow.h"

#include <vtkLogger.h>
#include <vtkObject.h>

#include <cstring>
#include <iostream>

namespace
{

void PrintHelp()
{
  std::cout
    << "pointdetail: multiresolution, detail-preserving editing of point-sampled geometry\n\n"
       "usage: pointdetail <command> [options]\n"
       "       pointdetail <command> --help\n\ncommands:\n";
  for (const auto& command : pointdetail::cli::AllCommands())
  {
    std::cout << "  " << command.Name << std::string(14 - std::strlen(command.Name), ' ')
              << command.Summary << "\n";
  }
  std::cout
    << "\nFiles: PLY, OBJ, OFF, XYZ and VTP, chosen by extension. Progress goes to stderr.\n";
}

} // namespace

int main(int argc, char* argv[])
{
  // VTK's own log lines would drown the stage progress; its errors still reach stderr
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_WARNING);
  pointdetail::cli::ConciseOutputWindow::Install();
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
    !std::strcmp(argv[1], "help"))
  {
    PrintHelp();
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  for (const auto& command : pointdetail::cli::AllCommands())
  {
    if (name != command.Name)
    {
      continue;
    }
    pointdetail::cli::Arguments arguments(argv + 2, argv + argc);
    for (const auto& a : arguments)
    {
      if (a == "--help" || a == "-h")
      {
        std::cout << "usage: pointdetail " << command.Name << " [options]\n\n"
                  << command.Summary << "\n\noptions:\n"
                  << command.Usage;
        return 0;
      }
    }
    try
    {
      return command.Run(arguments);
    }
    catch (const pointdetail::cli::UsageError& e)
    {
      std::cerr << "pointdetail " << command.Name << ": " << e.what() << "\n(see pointdetail "
                << command.Name << " --help)\n";
      return 2;
    }
    catch (const std::exception& e)
    {
      std::cerr << "pointdetail " << command.Name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "pointdetail: unknown command '" << name << "' (see pointdetail --help)\n";
  return 2;
}
