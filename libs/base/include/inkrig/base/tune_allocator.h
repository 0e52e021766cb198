#pragma once

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace inkrig {

/// Process-wide allocator setting for programs that rebuild models over and over (the studio,
/// the command line, the benchmarks). glibc gives freed memory at the top of the heap back to
/// the system once more than 128 KiB is free, so every rebuild of a few-megabyte mesh pays
/// for fresh zeroed pages again (measured: the smooth inflation of the lobster took 3.5× as
/// long). Keeping up to 64 MiB of freed memory avoids that. Call once, first thing in main().
inline void keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
}

}  // namespace inkrig
