// PointDetail command line: the PNG renderings of the whole-pipeline commands, into one folder
// at one size; a failure is a CommandError naming the image.
#pragma once

#include "CommandLineArguments.h"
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

/// The --image-size option (width and height in pixels), `fallback` when absent; a UsageError
/// outside 16 to 8192.
inline int ImageSizeOption(const CommandLineArguments& args, int fallback)
{
  const int size = args.Integer("image-size", fallback);
  if (size < 16 || size > 8192)
  {
    throw UsageError("--image-size must be between 16 and 8192 pixels");
  }
  return size;
}

} // namespace pointdetail::cli
