#pragma once
// The value of one attribute in the text of an XML start tag, for the VTK-free checks that read
// VTK XML files before VTK does. No entity decoding: the attributes read are numbers and words.
#include <cctype>
#include <string_view>

namespace shellmaps {

// The value of attribute `name` in `tag` (the text from '<' to before '>'), or empty when absent.
inline std::string_view xml_attribute(std::string_view tag, std::string_view name) {
  for (size_t p = tag.find(name); p != std::string_view::npos; p = tag.find(name, p + 1)) {
    const bool starts = p > 0 && std::isspace(static_cast<unsigned char>(tag[p - 1]));
    const size_t q = p + name.size();
    if (!starts || tag.substr(q, 2) != "=\"") continue;
    const size_t end = tag.find('"', q + 2);
    if (end == std::string_view::npos) return {};
    return tag.substr(q + 2, end - q - 2);
  }
  return {};
}

}  // namespace shellmaps
