// libFuzzer target: the .xyz reader must never crash, hang or leak on any input.
#include <cstddef>
#include <cstdint>
#include <exception>

#include "reliquary/scan_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    rq::read_point_cloud_from_memory(reinterpret_cast<const char*>(data), size, "fuzz.xyz");
  } catch (const std::exception&) {
    // Errors are fine; crashes, hangs and sanitizer reports are not.
  }
  return 0;
}
