// PointDetail command line: the subcommands. Each declares its options on its CLI11 subcommand
// and returns what runs it once they are parsed; errors are reported by throwing (see
// main.cxx).
#pragma once

#include "CommandOptions.h"

#include <vector>

namespace pointdetail::cli
{

struct Command
{
  const char* Name;
  const char* Summary;
  Runner (*Declare)(CLI::App& command);
};

/// Every subcommand, in the order `pointdetail --help` lists them.
const std::vector<Command>& AllCommands();

Runner DeclareMainJob(CLI::App& command);
Runner DeclareGallery(CLI::App& command);
Runner DeclareLoops(CLI::App& command);
Runner DeclareTransplant(CLI::App& command);
Runner DeclareSelect(CLI::App& command);
Runner DeclareParameterize(CLI::App& command);
Runner DeclareFit(CLI::App& command);
Runner DeclareExtract(CLI::App& command);
Runner DeclareMap(CLI::App& command);
Runner DeclareBlend(CLI::App& command);
Runner DeclareTransfer(CLI::App& command);
Runner DeclareMix(CLI::App& command);
Runner DeclareDirectFFD(CLI::App& command);
Runner DeclareSculpt(CLI::App& command);
Runner DeclareTwist(CLI::App& command);
Runner DeclareStretch(CLI::App& command);
Runner DeclarePaste(CLI::App& command);
Runner DeclareResample(CLI::App& command);

} // namespace pointdetail::cli
