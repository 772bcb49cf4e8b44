// PointDetail command line: the subcommands. Each takes its arguments (after the subcommand's
// name) and returns the process exit code; errors are reported by throwing (see main.cxx).
#pragma once

#include <string>
#include <vector>

namespace pointdetail::cli
{

using Arguments = std::vector<std::string>;

struct Command
{
  const char* Name;
  const char* Summary;
  const char* Usage; // the options, one per line
  int (*Run)(const Arguments&);
};

/// Every subcommand, in the order `pointdetail --help` lists them.
const std::vector<Command>& AllCommands();

int RunMainJob(const Arguments& arguments);
int RunGallery(const Arguments& arguments);
int RunLoops(const Arguments& arguments);
int RunTransplant(const Arguments& arguments);
int RunSelect(const Arguments& arguments);
int RunParameterize(const Arguments& arguments);
int RunFit(const Arguments& arguments);
int RunExtract(const Arguments& arguments);
int RunMap(const Arguments& arguments);
int RunBlend(const Arguments& arguments);
int RunTransfer(const Arguments& arguments);
int RunMix(const Arguments& arguments);
int RunDirectFFD(const Arguments& arguments);
int RunSculpt(const Arguments& arguments);
int RunTwist(const Arguments& arguments);
int RunStretch(const Arguments& arguments);
int RunPaste(const Arguments& arguments);
int RunResample(const Arguments& arguments);

} // namespace pointdetail::cli
