// PointDetail command line: runs pipeline stages with their progress on stderr and their
// time recorded, and prints the per-stage timing table at the end.
#pragma once

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;

namespace pointdetail::cli
{

class StageReporter
{
public:
  explicit StageReporter(bool quiet = false);

  /// Updates `algorithm`, showing its progress events as "stage: 42%" on stderr; what it warns
  /// of, a line each. Throws CommandError saying what the algorithm said when it fails (said
  /// once: VTK's own report and the executive's are not printed).
  void Run(const std::string& stage, vtkAlgorithm* algorithm, long long points);

  /// Times a step that is not a VTK algorithm (reading, writing, rendering).
  void Record(const std::string& stage, double seconds, long long points);

  /// "stage | points | seconds" rows, and the total.
  std::string Table() const;

private:
  struct Row
  {
    std::string Stage;
    long long Points;
    double Seconds;
  };
  std::vector<Row> Rows;
  bool Quiet;
};

/// Runs one stage on `input` through `reporter`; throws CommandError when it fails.
void RunStage(
  StageReporter& reporter, const std::string& stage, vtkAlgorithm* algorithm, vtkPolyData* input);

/// A stage command's run: the stage on `input`, its progress on stderr unless `quiet`, then its
/// output port 0 written to `output` and, when `second` is not empty, port 1 to `second`.
void RunStageAndWrite(const std::string& stage, vtkAlgorithm* algorithm, vtkPolyData* input,
  bool quiet, const std::string& output, const std::string& second = "");

} // namespace pointdetail::cli
