#pragma once

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace inkrig {

/// Process-wide allocator setting for programs that rebuild models over and over (the studio,
/// the command line, the benchmarks). glibc gives freed memory at the top of the heap back to
/// the system once more than 128 KiB is free, and serves blocks over 128 KiB straight from
/// the system, so every rebuild of a mesh pays for fresh zeroed pages again (measured: the
/// smooth inflation of the lobster took 3.5× as long; a 165 000-vertex rebuild spent a third
/// of its time in page faults). Keeping up to 256 MiB of freed memory, and taking blocks up to
/// 32 MiB from the heap, avoids that. Call once, first thing in main().
inline void keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
}

}  // namespace inkrig
