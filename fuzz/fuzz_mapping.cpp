// The mapping file (`inkrig retarget --mapping`), and the mappings it accepts used to retarget
// a short walk onto the doll.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "inkrig/document/project_file.h"

using namespace inkrig;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto mapping = document::readMotionMapping(fuzz::bytesOf(data, size));
    if (!mapping)
        return 0;
    const QByteArray written = document::writeMotionMapping(*mapping);
    const auto reread = document::readMotionMapping(written);
    if (!reread)
        fuzz::brokenPromise("a written mapping does not read back: " + reread.error().message);
    if (!(*reread == *mapping))
        fuzz::brokenPromise("a written mapping reads back different");
    fuzz::retargetOntoDoll(fuzz::walkClip(), *mapping);
    return 0;
}
