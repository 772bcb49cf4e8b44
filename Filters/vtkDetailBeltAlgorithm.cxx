#include "vtkDetailBeltAlgorithm.h"

#include <vtkMultiProcessController.h>

vtkDetailBeltAlgorithm::vtkDetailBeltAlgorithm() = default;

vtkDetailBeltAlgorithm::~vtkDetailBeltAlgorithm() = default;

void vtkDetailBeltAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RegionShape: " << (this->RegionShape == Disk ? "Disk" : "Rectangle") << "\n";
  os << indent << "EffectiveRegion: " << this->EffectiveRegion[0] << " " << this->EffectiveRegion[1]
     << " " << this->EffectiveRegion[2] << " " << this->EffectiveRegion[3] << "\n";
  os << indent << "FilterRegion: " << this->FilterRegion[0] << " " << this->FilterRegion[1] << " "
     << this->FilterRegion[2] << " " << this->FilterRegion[3] << "\n";
  os << indent << "Center: " << this->Center[0] << " " << this->Center[1] << "\n";
  os << indent << "EffectiveRadius: " << this->EffectiveRadius << "\n";
  os << indent << "FilterRadius: " << this->FilterRadius << "\n";
}
