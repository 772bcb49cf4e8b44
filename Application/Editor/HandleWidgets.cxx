#include "HandleWidgets.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkHandleWidget.h>
#include <vtkPointHandleRepresentation3D.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace pointdetail::editor
{

namespace
{
vtkPointHandleRepresentation3D* Representation(vtkHandleWidget* handle)
{
  return static_cast<vtkPointHandleRepresentation3D*>(handle->GetRepresentation());
}
} // namespace

HandleWidgets::HandleWidgets(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer)
  : Interactor(interactor)
  , Renderer(renderer)
{
  this->Callback->SetClientData(this);
  this->Callback->SetCallback([](vtkObject* caller, unsigned long event, void* self, void*) {
    static_cast<HandleWidgets*>(self)->OnInteraction(caller, event);
  });
}

HandleWidgets::~HandleWidgets()
{
  this->Clear();
}

void HandleWidgets::Clear()
{
  for (List* list : { &this->Lattice, &this->Surface })
  {
    for (auto& handle : *list)
    {
      handle->Off();
      handle->SetInteractor(nullptr);
    }
    list->clear();
  }
  this->Moving = nullptr;
}

vtkSmartPointer<vtkHandleWidget> HandleWidgets::Make(
  const Position& at, const std::array<double, 3>& color, float priority)
{
  vtkNew<vtkPointHandleRepresentation3D> representation;
  representation->SetHandleSize(12);
  representation->AllOff();
  representation->SetWorldPosition(const_cast<double*>(at.data()));
  representation->GetProperty()->SetColor(color[0], color[1], color[2]);
  representation->GetSelectedProperty()->SetColor(0.9, 0.1, 0.1);
  auto handle = vtkSmartPointer<vtkHandleWidget>::New();
  handle->SetPriority(priority); // where two handles overlap, the higher takes the drag
  handle->SetInteractor(this->Interactor);
  handle->SetDefaultRenderer(this->Renderer);
  handle->SetRepresentation(representation);
  for (const unsigned long event : { vtkCommand::StartInteractionEvent,
         vtkCommand::InteractionEvent, vtkCommand::EndInteractionEvent })
  {
    handle->AddObserver(event, this->Callback);
  }
  handle->On();
  return handle;
}

void HandleWidgets::Show(const std::vector<Position>& lattice, const std::vector<Position>& surface)
{
  this->Clear();
  for (const auto& p : lattice)
  {
    this->Lattice.push_back(this->Make(p, { 0.1, 0.2, 0.8 }, 0.5f));
  }
  for (const auto& p : surface)
  {
    this->Surface.push_back(this->Make(p, { 0.8, 0.1, 0.6 }, 0.6f));
  }
}

void HandleWidgets::Follow(
  const std::vector<Position>& lattice, const std::vector<Position>& surface)
{
  auto follow = [this](const List& list, const std::vector<Position>& positions) {
    for (std::size_t h = 0; h < list.size() && h < positions.size(); ++h)
    {
      if (list[h].GetPointer() != this->Moving)
      {
        Representation(list[h])->SetWorldPosition(const_cast<double*>(positions[h].data()));
      }
    }
  };
  follow(this->Lattice, lattice);
  follow(this->Surface, surface);
}

std::vector<HandleWidgets::Position> HandleWidgets::LatticePositions() const
{
  std::vector<Position> positions;
  for (const auto& handle : this->Lattice)
  {
    Position p;
    Representation(handle)->GetWorldPosition(p.data());
    positions.push_back(p);
  }
  return positions;
}

void HandleWidgets::OnInteraction(vtkObject* caller, unsigned long event)
{
  auto indexIn = [caller](const List& list) {
    const auto found = std::find_if(list.begin(), list.end(),
      [caller](const vtkSmartPointer<vtkHandleWidget>& h) { return h.GetPointer() == caller; });
    return found == list.end() ? -1 : static_cast<int>(found - list.begin());
  };
  const int k = indexIn(this->Lattice);
  const int s = indexIn(this->Surface);
  if ((k < 0 && s < 0) || !this->Dragged)
  {
    return;
  }
  this->Moving = static_cast<vtkHandleWidget*>(caller);
  Position p;
  Representation(this->Moving)->GetWorldPosition(p.data());
  const Phase phase = event == vtkCommand::StartInteractionEvent ? Phase::Begin
    : event == vtkCommand::EndInteractionEvent                   ? Phase::End
                                                                 : Phase::Move;
  // (the callee may show new handles: nothing of this one is used after the call)
  this->Dragged(k >= 0 ? Kind::Lattice : Kind::Surface, k >= 0 ? k : s, phase, p);
  if (phase == Phase::End)
  {
    this->Moving = nullptr;
  }
}

} // namespace pointdetail::editor
