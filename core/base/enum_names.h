#pragma once
// Names of enum values from one table per enum, so that each enum's to_string and parse are
// one line each: the table is the single place its names are written.
// Spec: none of its own; the names of methods and energies (spec §3-§4, §10) live in these tables.
#include <cstddef>
#include <string>
#include <utility>

namespace shellmaps {

template <class E>
using EnumName = std::pair<E, const char*>;

// The name of e in the table, or "unknown" when the table does not list e.
template <class E, std::size_t N>
const char* enum_name(const EnumName<E> (&table)[N], E e) {
  for (const auto& entry : table)
    if (entry.first == e) return entry.second;
  return "unknown";
}

// Sets e to the value the table names s; false (e unchanged) when no entry has that name.
template <class E, std::size_t N>
bool parse_enum_name(const EnumName<E> (&table)[N], const std::string& s, E& e) {
  for (const auto& entry : table)
    if (s == entry.second) {
      e = entry.first;
      return true;
    }
  return false;
}

}  // namespace shellmaps
