// PointDetail core: the exceptions the algorithms throw.
//
// Core code reports bad input by throwing; the VTK filters catch, print the message with
// vtkErrorMacro and fail the pipeline update.
#pragma once

#include <stdexcept>
#include <string>

namespace pointdetail
{

/// Input the algorithm cannot work with, or a computation that cannot succeed.
class Error : public std::runtime_error
{
public:
  explicit Error(const std::string& message)
    : std::runtime_error(message)
  {
  }
};

/// A patch that is not disk-like because its rim, as the neighbour graph sees it, does not close
/// round it: a wider neighbourhood may see it close (a sparse or stretched sampling).
class RimNotClosed : public Error
{
public:
  using Error::Error;
};

/// Thrown through an algorithm when its progress callback asks it to stop (no Error: nothing
/// went wrong).
class Cancelled : public std::runtime_error
{
public:
  Cancelled()
    : std::runtime_error("cancelled")
  {
  }
};

} // namespace pointdetail
