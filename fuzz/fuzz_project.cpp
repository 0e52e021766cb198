// The project loader: a project file read (libs/document project_file), written and read
// back, and loaded as a document would load it (every stage recomputed).

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "inkrig/document/document_state.h"
#include "inkrig/document/project_file.h"

using namespace inkrig;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto read = document::readProject(fuzz::bytesOf(data, size));
    if (!read)
        return 0;
    const QByteArray written = document::writeProject(read->project, read->recoveryOf);
    const auto reread = document::readProject(written);
    if (!reread)
        fuzz::brokenPromise("a written project does not read back: " + reread.error().message);
    if (document::writeProject(reread->project, reread->recoveryOf) != written)
        fuzz::brokenPromise("a written project reads back different");
    std::vector<std::string> warnings;
    (void)document::stateOfProject(read->project, &warnings);
    return 0;
}
