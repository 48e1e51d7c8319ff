// libFuzzer target: the .e57 reader (header, page CRCs, XML, packets, bit unpacking) and
// e57_info must never crash, hang or leak on any input.
#include <cstddef>
#include <cstdint>
#include <exception>

#include "reliquary/e57_io.h"
#include "reliquary/scan_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    rq::e57_info_from_memory(reinterpret_cast<const char*>(data), size, "fuzz.e57");
  } catch (const std::exception&) {
  }
  try {
    rq::read_point_cloud_from_memory(reinterpret_cast<const char*>(data), size, "fuzz.e57");
  } catch (const std::exception&) {
    // Errors are fine; crashes, hangs and sanitizer reports are not.
  }
  return 0;
}
