#include "ProcessGroup.h"

namespace pointdetail
{

const ProcessGroup& ProcessGroup::Single()
{
  static const ProcessGroup one;
  return one;
}

} // namespace pointdetail
