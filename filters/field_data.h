#pragma once
// One-value field data arrays, the way every filter reports its figures (GlobalL2Stretch,
// MappedPoints, Method, ...): each call replaces any array of the same name.
#include <string>

#include "shellmapsFiltersModule.h"

class vtkFieldData;

namespace shellmaps {

SHELLMAPSFILTERS_EXPORT void set_field_value(vtkFieldData* fd, const char* name, double value);      // vtkDoubleArray
SHELLMAPSFILTERS_EXPORT void set_field_count(vtkFieldData* fd, const char* name, long long value);   // vtkIdTypeArray
SHELLMAPSFILTERS_EXPORT void set_field_flag(vtkFieldData* fd, const char* name, bool value);         // vtkIntArray 0/1
SHELLMAPSFILTERS_EXPORT void set_field_text(vtkFieldData* fd, const char* name, const std::string& value);  // vtkStringArray

}  // namespace shellmaps
