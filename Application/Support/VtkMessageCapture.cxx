// PointDetail application support: catching what VTK says (see VtkMessageCapture.h).
#include "VtkMessageCapture.h"

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>

#include <cctype>
#include <string_view>

namespace pointdetail::io
{
namespace
{

void CollectVtkMessage(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* messages = static_cast<VtkMessageCapture::Collected*>(clientData);
  const char* text = static_cast<const char*>(callData);
  if (!messages || !text)
  {
    return; // (a capture that ended: an object may keep the command longer)
  }
  // VTK prefixes "ERROR: In file, line N\nvtkClass (0x...): "; keep what follows
  std::string_view message(text);
  const auto start = message.find("): ");
  if (start != std::string_view::npos)
  {
    message = message.substr(start + 3);
  }
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
  {
    message.remove_suffix(1);
  }
  // the executive's "Algorithm X returned failure for request: <dump>" says nothing more
  if (message.find("returned failure for request") != std::string_view::npos)
  {
    messages->RequestFailed = true;
    return;
  }
  std::string& list = event == vtkCommand::ErrorEvent ? messages->Errors : messages->Warnings;
  if (!message.empty())
  {
    list += (list.empty() ? "" : "; ") + std::string(message);
  }
}

} // namespace

VtkMessageCapture::VtkMessageCapture(std::initializer_list<vtkObject*> objects)
  : Callback(vtkSmartPointer<vtkCallbackCommand>::New())
{
  this->Callback->SetCallback(CollectVtkMessage);
  this->Callback->SetClientData(&this->Messages);
  for (vtkObject* object : objects)
  {
    this->Observe(object);
  }
}

VtkMessageCapture::VtkMessageCapture(vtkAlgorithm* algorithm)
  : VtkMessageCapture({ algorithm, algorithm->GetExecutive() })
{
}

void VtkMessageCapture::Observe(vtkObject* object)
{
  if (object)
  {
    this->Observed.emplace_back(object,
      std::vector<unsigned long>{ object->AddObserver(vtkCommand::ErrorEvent, this->Callback),
        object->AddObserver(vtkCommand::WarningEvent, this->Callback) });
  }
}

VtkMessageCapture::~VtkMessageCapture()
{
  this->Callback->SetClientData(nullptr);
  for (const auto& [object, tags] : this->Observed)
  {
    for (unsigned long tag : tags)
    {
      object->RemoveObserver(tag);
    }
  }
}

bool VtkMessageCapture::Failed(vtkAlgorithm* algorithm) const
{
  return this->Messages.RequestFailed || !this->Messages.Errors.empty() ||
    algorithm->GetErrorCode() != 0;
}

std::string VtkMessageCapture::Describe(const std::string& fallback) const
{
  return !this->Messages.Errors.empty() ? this->Messages.Errors
    : !this->Messages.Warnings.empty()  ? this->Messages.Warnings
                                        : fallback;
}

} // namespace pointdetail::io
