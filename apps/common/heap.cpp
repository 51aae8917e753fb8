// The tools' heap: large pages for the memory a run builds its models in.
//
// A cold tool run builds the model of the embedded libraries (~480 KB of XML become ~6 MB of elements,
// strings and indexes) and is over in a few tens of milliseconds, so first touches of fresh memory are a
// large share of its time: on the virtual build machines the tools run on, each 4 KiB page fault costs
// about 10 us, and a cold mxlint took ~1,500 of them (measured: docs/performance.md). The kernel can back
// a region with 2 MiB pages instead when asked (madvise MADV_HUGEPAGE, honoured when transparent huge
// pages are "always" or "madvise"), which turns those faults into a handful.
//
// glibc's malloc grows its main heap with brk in small steps, so the region to advise is made up front:
// one large block is taken from the heap top (the mmap threshold raised for it) and freed again, leaving
// a top chunk the following allocations are carved from, and the 2 MiB-aligned interior of it is
// advised. Freed memory is kept rather than trimmed back to the system below kHeapReserve. Nothing
// changes for correctness; where huge pages are off, the advice is ignored.
#include "common/cli.h"

#include <cstdint>
#include <cstdlib>
#include <malloc.h>
#include <sys/mman.h>

namespace mxkit::cli {

namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kHeapReserve = std::size_t{24} << 20;
// The largest mmap threshold glibc accepts on 64-bit systems; the reserve must stay below it.
constexpr int kLargestMmapThreshold = 32 << 20;
}  // namespace

void prepareHeap() {
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE) && !defined(__SANITIZE_ADDRESS__)
    // (Under AddressSanitizer malloc is the sanitizer's own; none of this applies.)
    if (mallopt(M_MMAP_THRESHOLD, kLargestMmapThreshold) == 0) return;
    mallopt(M_TRIM_THRESHOLD, kLargestMmapThreshold);
    void* block = std::malloc(kHeapReserve);
    if (block) {
        auto begin = (reinterpret_cast<std::uintptr_t>(block) + kHugePage - 1) & ~(kHugePage - 1);
        auto end = (reinterpret_cast<std::uintptr_t>(block) + kHeapReserve) & ~(kHugePage - 1);
        if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
        std::free(block);
        // The block's start up to the first 2 MiB boundary cannot have large pages, and the allocations
        // that follow would be carved from it first (a cold lint took ~250 small-page faults there). A
        // spacer allocated from the heap top and kept takes it out of use; it is never touched, so it costs
        // address space, not memory. malloc(n) from the top takes n + 8 rounded up to 16 bytes (its header),
        // so the next allocation starts at the boundary.
        std::size_t head = begin - reinterpret_cast<std::uintptr_t>(block);
        if (end > begin && head >= 4096) {
            // (volatile: a pointer stored and never read again is dead to the compiler, and GCC would
            // drop the malloc along with it.)
            [[maybe_unused]] static void* volatile spacer = nullptr;
            spacer = std::malloc(head - 8);
        }
    }
    // Large buffers (images) are mapped and unmapped on their own again. Not from 128 KiB, glibc's
    // starting point: a threshold set by mallopt stays where it is set (glibc's own one rises after the
    // first large free), and files of a few hundred KiB, read one after another, would each be mapped and
    // faulted in afresh.
    mallopt(M_MMAP_THRESHOLD, 4 << 20);
#endif
}

}  // namespace mxkit::cli
