// pointdetail: the PointDetail command-line tool.
//
//   pointdetail run                 the whole pipeline on the default model
//   pointdetail <stage> --help      one stage on files (select, parameterize, fit, ...)
#include "Commands.h"
#include "ConciseOutputWindow.h"
#include "PointSetIO.h"

#include "Parallel.h"

#include <vtkLogger.h>
#include <vtkSMPTools.h>
#include <vtkVersion.h>

#include <iostream>
#include <map>
#include <string>

namespace
{

const char* const Files =
  "Files, chosen by extension: PLY, OBJ, OFF, XYZ, VTP, and the scanners' LAS, E57, PTS, PTX, PCD\n"
  "and text columns (TXT, ASC, CSV; a header line names them). Progress goes to stderr.";

// The subcommand the command line named, or null.
const CLI::App* Chosen(const CLI::App& tool)
{
  for (const CLI::App* command : tool.get_subcommands({}))
  {
    if (command->parsed())
    {
      return command;
    }
  }
  return nullptr;
}

// The first word of the command line that is no option (nor --threads' or --columns' value): the
// command.
std::string FirstWord(int argc, char* argv[])
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string word = argv[i];
    if (word == "--threads" || word == "--columns")
    {
      ++i;
    }
    else if (word.empty() || word[0] != '-')
    {
      return word;
    }
  }
  return {};
}

int UsageFailure(const CLI::App& tool, const std::string& message)
{
  const CLI::App* command = Chosen(tool);
  const std::string name = command ? "pointdetail " + command->get_name() : "pointdetail";
  std::cerr << name << ": " << message << "\n(see " << name << " --help)\n";
  return 2;
}

std::string Threads(std::size_t count)
{
  return std::to_string(count) + (count == 1 ? " thread" : " threads");
}

// The version, and what a bug report needs besides: the VTK, its SMP backend and the threads.
void PrintVersion()
{
  std::cout << "pointdetail " POINTDETAIL_VERSION "\n"
            << "VTK " << vtkVersion::GetVTKVersion() << ", SMP backend "
            << vtkSMPTools::GetBackend() << " on "
            << Threads(static_cast<std::size_t>(vtkSMPTools::GetEstimatedNumberOfThreads()))
            << "; the stages on " << Threads(pointdetail::GetThreadCount()) << "\n";
}

} // namespace

int main(int argc, char* argv[])
{
  using namespace pointdetail::cli;
  // VTK's own log lines would drown the stage progress; its errors still reach stderr
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_WARNING);
  ConciseOutputWindow::Install();

  CLI::App tool("pointdetail: multiresolution, detail-preserving editing of point-sampled geometry",
    "pointdetail");
  tool.set_version_flag(""); // (ours below: after --threads has been applied)
  bool version = false;
  tool.add_flag("--version", version,
    "print the version, the VTK it runs on and the threads the stages take, and exit");
  int threads = 0;
  tool
    .add_option("--threads", threads,
      "threads the stages run on (default: one per core); also after the command")
    ->type_name("N")
    ->check(CLI::Range(1, 4096).description(""));
  std::string columns;
  tool
    .add_option("--columns", columns,
      "the names of a text file's columns (x,y,z,_,intensity,r,g,b,nx,ny,nz...; _ skips one) "
      "where it has no header line; also after the command")
    ->type_name("NAMES");
  tool.fallthrough(); // --threads and --columns after the command's name too
  std::map<const CLI::App*, Runner> runners;
  for (const Command& command : AllCommands())
  {
    CLI::App* sub = tool.add_subcommand(command.Name, command.Summary);
    sub->footer(std::string(Files) +
      "\n--threads N, before or after the command: the threads the " +
      "stages run on (default: one per core).\n--columns NAMES, likewise: the columns of text " +
      "files without a header line.");
    runners[sub] = command.Declare(*sub);
  }
  tool.footer(
    std::string(Files) + "\npointdetail <command> --help lists the options of a command.");
  if (argc < 2)
  {
    std::cout << tool.help();
    return 2;
  }
  try
  {
    tool.parse(argc, argv);
  }
  catch (const CLI::CallForHelp& e)
  {
    return tool.exit(e);
  }
  catch (const CLI::ExtrasError& e)
  {
    const std::string word = FirstWord(argc, argv);
    return UsageFailure(tool,
      Chosen(tool) || word.empty() ? std::string(e.what()) : "unknown command '" + word + "'");
  }
  catch (const CLI::ParseError& e)
  {
    return UsageFailure(tool, e.what());
  }
  if (threads > 0)
  {
    pointdetail::SetThreadCount(static_cast<std::size_t>(threads));
    vtkSMPTools::Initialize(threads);
  }
  pointdetail::io::SetTextColumns(columns);
  if (version)
  {
    PrintVersion();
    return 0;
  }
  const CLI::App* command = Chosen(tool);
  if (!command)
  {
    return UsageFailure(tool, "which command? (see the list in pointdetail --help)");
  }
  try
  {
    return runners.at(command)();
  }
  catch (const UsageError& e)
  {
    return UsageFailure(tool, e.what());
  }
  catch (const std::exception& e)
  {
    std::cerr << "pointdetail " << command->get_name() << ": error: " << e.what() << "\n";
    return 1;
  }
}
