// PointDetail command line: the PNG renderings of the whole-pipeline commands, into one folder
// at one size; a failure is a CommandError naming the image.
#pragma once

#include "CommandSupport.h"
#include "OffscreenRendering.h"

#include <filesystem>
#include <string>
#include <vector>

namespace pointdetail::cli
{

struct ImageWriter
{
  std::filesystem::path Folder;
  int Size;

  void operator()(const std::string& name, const std::vector<render::RenderItem>& items,
    const render::RenderView& view) const
  {
    std::string error;
    if (!render::RenderToPNG(
          items, (this->Folder / name).string(), this->Size, this->Size, error, view))
    {
      throw CommandError("rendering " + name + ": " + error);
    }
  }
};

} // namespace pointdetail::cli
