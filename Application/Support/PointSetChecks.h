// PointDetail application support: the checks of what a reader returns and of what is to be
// written, so that no cell refers to a point that is not there.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <vtkPolyData.h>

#include <string>

namespace pointdetail::io::detail
{

// True when `data` has points and every cell refers to existing points; else false with `error`
// set ("path: ...").
bool CheckReadData(vtkPolyData* data, const std::string& path, std::string& error);

// True when `data` has points, all of them finite, and every cell refers to existing points; else
// false with `error` set ("path: ...").
bool CheckWritableData(vtkPolyData* data, const std::string& path, std::string& error);

} // namespace pointdetail::io::detail
