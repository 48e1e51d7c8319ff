// The XML section of an E57 file -> E57Info (pugixml stays behind this header).
#pragma once
#include <string>

#include "reliquary/e57_io.h"

namespace rq::detail {

// Parses the XML section (already assembled from its pages). Fills scans and images of `info`;
// errors name the file and the byte offset inside the XML section.
void parse_e57_xml(const char* xml, size_t size, const std::string& name, E57Info& info);

}  // namespace rq::detail
