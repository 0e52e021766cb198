// SVG drawings: rendered and traced (libs/io read_svg).

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "inkrig/io/read_svg.h"

using namespace inkrig;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // A smaller raster than the default 1024 pixels: the same code, many more inputs a second.
    io::ReadOptions options;
    options.rasterSize = 256;
    (void)io::readSvg(fuzz::bytesOf(data, size), options);
    return 0;
}
