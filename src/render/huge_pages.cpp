#include "render/huge_pages.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "base/sanitizers.h"

namespace geofig::render {

namespace {
// Address space, not memory: untouched pages cost nothing. 1 GiB holds W1's
// buffers (about 80 MiB) many times over; a figure that needs more gets the
// rest from the heap as it grows, in ordinary pages.
constexpr size_t kReserve = size_t(1) << 30;
constexpr uintptr_t kHugePage = uintptr_t(2) << 20;
constexpr int kGlibcMmapMax = 65536, kGlibcTrimThreshold = 128 * 1024;  // glibc's defaults (mallopt(3))
}  // namespace

void back_the_heap_with_huge_pages() {
  if (base::kAddressSanitizer || std::getenv("GEOFIG_NO_HUGE_PAGES")) return;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables && std::strstr(tunables, "glibc.malloc.hugetlb")) return;
  // Every allocation from the heap, none mapped on its own (those would get
  // no huge pages and be unmapped when freed, and faulted in again for the
  // next frame); the heap never trimmed below the reserve.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 0x7fffffff);
  // One arena, the main one, for every thread: the PNG writer's rows and
  // llvmpipe's threads then come from the reserve too (a thread's own arena
  // is mapped apart, in ordinary pages: W1's PNG rows were 30 % of its faults).
  mallopt(M_ARENA_MAX, 1);
  char* const before = static_cast<char*>(sbrk(0));
  // volatile: a malloc whose block is only freed may be left out by the compiler.
  char* volatile block = static_cast<char*>(std::malloc(kReserve));
  if (block) block[0] = 0;
  char* const after = static_cast<char*>(sbrk(0));
  const bool grown = block && before != reinterpret_cast<char*>(-1) && after > before;
  if (grown) {
    const uintptr_t start = (reinterpret_cast<uintptr_t>(before) + kHugePage - 1) & ~(kHugePage - 1);
    const uintptr_t end = reinterpret_cast<uintptr_t>(after);
    if (end > start) madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);
  }
  std::free(block);
  if (!grown) {  // the heap could not grow (it came mapped, or not at all): glibc's defaults again
    mallopt(M_MMAP_MAX, kGlibcMmapMax);
    mallopt(M_TRIM_THRESHOLD, kGlibcTrimThreshold);
  }
}

}  // namespace geofig::render
