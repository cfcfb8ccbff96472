#include "io/collada_repair.h"

namespace io::detail {

namespace {

// Appends `suffix` to the value of every attribute `attribute` (e.g. ` id="`) in [begin, end).
void suffix_values(std::string* xml, size_t begin, size_t* end, const std::string& attribute,
                   const std::string& suffix) {
  for (size_t at = xml->find(attribute, begin); at != std::string::npos && at < *end;
       at = xml->find(attribute, at + 1)) {
    const size_t close = xml->find('"', at + attribute.size());
    if (close == std::string::npos || close >= *end) return;
    xml->insert(close, suffix);
    *end += suffix.size();
  }
}

}  // namespace

std::string separate_collada_clip_ids(const std::string& xml) {
  std::string out = xml;
  size_t index = 0;
  for (size_t at = out.find("<animation "); at != std::string::npos; at = out.find("<animation ", at + 1), ++index) {
    const size_t body = out.find('>', at);
    size_t end = out.find("</animation>", at);
    if (body == std::string::npos || end == std::string::npos) break;
    if (index == 0) continue;
    const std::string suffix = "-clip" + std::to_string(index);
    suffix_values(&out, body, &end, " id=\"", suffix);
    suffix_values(&out, body, &end, " source=\"#", suffix);
  }
  return out;
}

}  // namespace io::detail
