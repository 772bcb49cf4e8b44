// PointDetail application support: catching what VTK says (see VtkMessageCapture.h).
#include "VtkMessageCapture.h"

#include "TextParsing.h"

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>

#include <string_view>

namespace pointdetail::io::detail
{
namespace
{

void CollectVtkMessage(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* messages = static_cast<VtkMessages*>(clientData);
  const char* text = static_cast<const char*>(callData);
  if (!messages || !text)
  {
    return;
  }
  // VTK prefixes "ERROR: In file, line N\nvtkClass (0x...): "; keep what follows
  std::string_view message(text);
  const auto start = message.find("): ");
  if (start != std::string_view::npos)
  {
    message = message.substr(start + 3);
  }
  message = Trim(message);
  // the executive's "Algorithm X returned failure for request: <dump>" says nothing more
  if (message.find("returned failure for request") != std::string_view::npos)
  {
    messages->Failed = true;
    return;
  }
  std::string& list = event == vtkCommand::ErrorEvent ? messages->Errors : messages->Warnings;
  if (!message.empty())
  {
    list += (list.empty() ? "" : "; ") + std::string(message);
  }
}

} // namespace

vtkSmartPointer<vtkCallbackCommand> CatchMessages(vtkAlgorithm* algorithm, VtkMessages& messages)
{
  auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
  callback->SetCallback(CollectVtkMessage);
  callback->SetClientData(&messages);
  for (vtkObject* object :
    { static_cast<vtkObject*>(algorithm), static_cast<vtkObject*>(algorithm->GetExecutive()) })
  {
    object->AddObserver(vtkCommand::ErrorEvent, callback);
    object->AddObserver(vtkCommand::WarningEvent, callback);
  }
  return callback;
}

MessageScope::MessageScope(vtkAlgorithm* algorithm, VtkMessages& messages)
  : Algorithm(algorithm)
  , Callback(CatchMessages(algorithm, messages))
{
}

MessageScope::~MessageScope()
{
  this->Algorithm->RemoveObserver(this->Callback);
  if (vtkExecutive* executive = this->Algorithm->GetExecutive())
  {
    executive->RemoveObserver(this->Callback);
  }
}

bool Failed(const VtkMessages& messages, vtkAlgorithm* algorithm)
{
  return messages.Failed || !messages.Errors.empty() || algorithm->GetErrorCode() != 0;
}

std::string Describe(const VtkMessages& messages, const std::string& fallback)
{
  return !messages.Errors.empty() ? messages.Errors
    : !messages.Warnings.empty()  ? messages.Warnings
                                  : fallback;
}

} // namespace pointdetail::io::detail
