#pragma once
// The value of one attribute in the text of an XML start tag, for the VTK-free checks that read
// VTK XML files before VTK does. No entity decoding: the attributes read are numbers and words.
#include <cctype>
#include <string_view>

namespace shellmaps {

// The value of attribute `name` in `tag` (the text from '<' to before '>'), or empty when absent.
inline std::string_view xml_attribute(std::string_view tag, std::string_view name) {
  auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  for (size_t p = tag.find(name); p != std::string_view::npos; p = tag.find(name, p + 1)) {
    if (p == 0 || !space(tag[p - 1])) continue;
    size_t q = p + name.size();
    while (q < tag.size() && space(tag[q])) ++q;  // XML allows space around '='
    if (q >= tag.size() || tag[q] != '=') continue;
    ++q;
    while (q < tag.size() && space(tag[q])) ++q;
    if (q >= tag.size() || (tag[q] != '"' && tag[q] != '\'')) continue;
    const size_t end = tag.find(tag[q], q + 1);  // the value is quoted with ' or "
    if (end == std::string_view::npos) return {};
    return tag.substr(q + 1, end - q - 1);
  }
  return {};
}

}  // namespace shellmaps
