// PointDetail core: the processes a point set is split over, as the algorithms need them: sums,
// minima and gathers of plain values. The core stays free of MPI and VTK; the filters pass
// one made of a vtkMultiProcessController. With one process each operation is the identity.
#pragma once

#include <cstdint>
#include <vector>

namespace pointdetail
{

class ProcessGroup
{
public:
  virtual ~ProcessGroup() = default;

  virtual int Size() const { return 1; }
  virtual int Rank() const { return 0; }
  /// Every process passes as many values and gets the sums (or minima) over the processes.
  virtual void Sum(std::vector<double>& values) const { (void)values; }
  virtual void Minimum(std::vector<double>& values) const { (void)values; }
  /// Every process's values, one after the other in rank order, on every process.
  virtual std::vector<double> Gather(const std::vector<double>& values) const { return values; }
  virtual std::vector<std::int64_t> Gather(const std::vector<std::int64_t>& values) const
  {
    return values;
  }

  /// The one process: all the points are here.
  static const ProcessGroup& Single();

  double Sum(double value) const
  {
    std::vector<double> v{ value };
    this->Sum(v);
    return v[0];
  }
};

/// Records gathered from every process onto every process, in the order of their keys (a key
/// held by several processes: in the order of the processes).
struct KeyedRecords
{
  std::vector<std::int64_t> Keys;
  std::vector<int> Ranks;     // the process each came from
  std::vector<double> Values; // `Width` per record
  std::size_t Width = 0;

  std::size_t Size() const { return this->Keys.size(); }
  const double* Row(std::size_t k) const { return this->Values.data() + k * this->Width; }
};

/// Gathers this process's records (`keys`, and `width` values per key) from every process.
KeyedRecords GatherByKey(const ProcessGroup& group, const std::vector<std::int64_t>& keys,
  const std::vector<double>& values, std::size_t width);

/// The values (`width` per key) that the processes holding `keys` (those they own, distinct
/// across processes) give for the keys `wanted` here (the copies of points another process
/// owns): only the wanted records travel. Throws when a wanted key has no owner. Collective.
std::vector<double> ValuesAtKeys(const ProcessGroup& group, const std::vector<std::int64_t>& keys,
  const std::vector<double>& values, std::size_t width, const std::vector<std::int64_t>& wanted);

} // namespace pointdetail
