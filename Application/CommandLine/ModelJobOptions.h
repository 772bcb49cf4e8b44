// PointDetail command line: the options of the commands that run on a whole model and render
// what they did (run, gallery, loops): the model (the default one when left out), the output
// folder, the patch's seed and radius (chosen on the model when left out), the image size.
#pragma once

#include "CommandOptions.h"

#include <array>
#include <string>
#include <vector>

class vtkPolyData;

namespace pointdetail::cli
{

struct ModelJobOptions
{
  std::string Input;
  std::string Output; // (its initial value is the default)
  std::vector<double> Seed;
  double Radius = 0.0; // 0: RadiusFraction of the model's diagonal
  double RadiusFraction = 0.25;
  int ImageSize = 600;
  bool Quiet = false;

  /// Declares --input (`input` says what it is), --output, --seed, --radius, --image-size and
  /// --quiet, their defaults the values set before.
  void Declare(CLI::App& command, const std::string& input);

  /// The model's path: --input, or the default model.
  std::string InputPath() const;
  /// --seed, or one chosen on the model.
  std::array<double, 3> SeedOn(vtkPolyData* model) const;
  /// --radius, or RadiusFraction of the model's diagonal.
  double RadiusOn(vtkPolyData* model) const;
};

} // namespace pointdetail::cli
