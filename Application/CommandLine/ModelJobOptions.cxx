#include "ModelJobOptions.h"

#include "CommandSupport.h"
#include "ModelHelpers.h"

#include <sstream>

namespace pointdetail::cli
{

void ModelJobOptions::Declare(CLI::App& command, const std::string& input)
{
  AddOptionalFile(command, "--input", this->Input,
    input + " (default: the Stanford bunny from CGAL's sample data)");
  command.add_option("--output", this->Output, "the folder results go to")
    ->type_name("DIR")
    ->capture_default_str();
  AddNumbers(
    command, "--seed", this->Seed, "X,Y,Z", "the patch's centre (default: chosen on the model)", 3);
  std::ostringstream radius;
  radius << "geodesic radius of the patch (default: " << this->RadiusFraction
         << " of the model's diagonal)";
  command.add_option("--radius", this->Radius, radius.str())
    ->type_name("R")
    ->check(CLI::PositiveNumber.description(""));
  AddImageSize(command, this->ImageSize);
  AddQuiet(command, this->Quiet);
}

std::string ModelJobOptions::InputPath() const
{
  return this->Input.empty() ? DefaultModel() : this->Input;
}

std::array<double, 3> ModelJobOptions::SeedOn(vtkPolyData* model) const
{
  return this->Seed.empty() ? DefaultSeed(model)
                            : std::array<double, 3>{ this->Seed[0], this->Seed[1], this->Seed[2] };
}

double ModelJobOptions::RadiusOn(vtkPolyData* model) const
{
  return this->Radius > 0.0 ? this->Radius : this->RadiusFraction * Diagonal(model);
}

} // namespace pointdetail::cli
