// On these VMs the first touch of fresh memory dominates a one-figure run
// (about 2.7 ms per MiB, measured on these machines): a 1600x1200 figure's buffers cost
// more to fault in than to render. glibc's malloc can back large allocations
// with transparent huge pages, but only when GLIBC_TUNABLES says so before
// the process starts. This re-executes the program once with
// glibc.malloc.hugetlb=1 added (a probe measured 560 -> 260 ms); it returns
// normally when that is already set, when GEOFIG_NO_HUGE_PAGES is set, or
// when re-executing fails.
#pragma once

namespace geofig::render {

void relaunch_with_huge_pages(char** argv);

}  // namespace geofig::render
