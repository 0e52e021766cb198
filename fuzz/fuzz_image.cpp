// Images (PNG, GIF, JPEG) decoded and traced, as `inkrig mesh drawing.png` reads them
// (libs/io readOutlineData() → trace_image).

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "inkrig/io/read_outlines.h"

using namespace inkrig;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // Content that is none of the types reads as the extension says: a PNG.
    (void)io::readOutlineData(fuzz::bytesOf(data, size), "fuzz.png");
    return 0;
}
