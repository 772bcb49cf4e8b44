#include "vtkPointDetailArrays.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkPointDetailArrays);
