// The outline file reader (JSON), and what it accepts written and read back.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "inkrig/io/read_outline_json.h"
#include "inkrig/io/write_outline_json.h"

using namespace inkrig;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto read = io::readOutlineJson(fuzz::bytesOf(data, size));
    if (!read)
        return 0;
    const QByteArray written = io::writeOutlineJson(read->outlines);
    const auto reread = io::readOutlineJson(written);
    if (!reread)
        fuzz::brokenPromise("written outlines do not read back: " + reread.error().message);
    if (io::writeOutlineJson(reread->outlines) != written)
        fuzz::brokenPromise("written outlines read back different");
    return 0;
}
