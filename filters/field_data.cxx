#include "field_data.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

namespace shellmaps {
namespace {

template <typename Array, typename Value>
void set_one(vtkFieldData* fd, const char* name, const Value& value) {
  fd->RemoveArray(name);
  vtkNew<Array> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

}  // namespace

void set_field_value(vtkFieldData* fd, const char* name, double value) { set_one<vtkDoubleArray>(fd, name, value); }

void set_field_count(vtkFieldData* fd, const char* name, long long value) {
  set_one<vtkIdTypeArray>(fd, name, static_cast<vtkIdType>(value));
}

void set_field_flag(vtkFieldData* fd, const char* name, bool value) { set_one<vtkIntArray>(fd, name, value ? 1 : 0); }

void set_field_text(vtkFieldData* fd, const char* name, const std::string& value) {
  set_one<vtkStringArray>(fd, name, value);
}

}  // namespace shellmaps
