/**
 * @class   vtkPointDetailXMLDataParser
 * @brief   vtkXMLDataParser that reads appended data with any expat
 *
 * VTK's XML readers stop feeding expat at the `<AppendedData>` element and read the bytes after
 * its `_` marker themselves. Expat 2.6 (and Debian 12's 2.5.0 since its security update
 * deb12u5) defers reparsing a token until more input has arrived, so the element is not yet
 * reported when VTK stops, VTK feeds on, and expat fails on the binary data ("not well-formed
 * (invalid token)"): every appended file, base64 or raw, fails to read. This parser switches
 * that deferral off (XML_SetReparseDeferralEnabled) where the expat PointDetail was built with
 * offers it, and is vtkXMLDataParser otherwise.
 *
 * @sa vtkPointDetailXMLPolyDataReader vtkPointDetailXMLPPolyDataReader
 */
#ifndef vtkPointDetailXMLDataParser_h
#define vtkPointDetailXMLDataParser_h

#include "PointDetailFiltersModule.h"

#include <vtkXMLDataParser.h>

class POINTDETAILFILTERS_EXPORT vtkPointDetailXMLDataParser : public vtkXMLDataParser
{
public:
  static vtkPointDetailXMLDataParser* New();
  vtkTypeMacro(vtkPointDetailXMLDataParser, vtkXMLDataParser);

  /// True when this build can switch expat's reparse deferral off (its expat.h declares
  /// XML_SetReparseDeferralEnabled); an expat without it does not defer either.
  static bool CanDisableReparseDeferral();

protected:
  vtkPointDetailXMLDataParser() = default;
  ~vtkPointDetailXMLDataParser() override = default;

  int CreateParser() override;

private:
  vtkPointDetailXMLDataParser(const vtkPointDetailXMLDataParser&) = delete;
  void operator=(const vtkPointDetailXMLDataParser&) = delete;
};

#endif
