#include "vtkPointDetailXMLDataParser.h"

#include <vtkObjectFactory.h>

#include <expat.h>

vtkStandardNewMacro(vtkPointDetailXMLDataParser);

bool vtkPointDetailXMLDataParser::CanDisableReparseDeferral()
{
#ifdef POINTDETAIL_HAVE_XML_SETREPARSEDEFERRALENABLED
  return true;
#else
  return false;
#endif
}

int vtkPointDetailXMLDataParser::CreateParser()
{
  if (!this->Superclass::CreateParser())
  {
    return 0;
  }
#ifdef POINTDETAIL_HAVE_XML_SETREPARSEDEFERRALENABLED
  XML_SetReparseDeferralEnabled(static_cast<XML_Parser>(this->Parser), XML_FALSE);
#endif
  return 1;
}
