// On these VMs the first touch of fresh memory dominates a one-figure run
// (about 2.7 ms per MiB, measured on these machines): a 1600x1200 figure's
// buffers cost more to fault in than to render. Backed by transparent huge
// pages (the kernel gives them to memory that asks with MADV_HUGEPAGE), a
// buffer faults in 2 MiB at a time instead of 4 KiB.
//
// This asks for them in the process itself, before any thread starts: it
// grows the heap once by a reserve (address space only: nothing is touched),
// marks it MADV_HUGEPAGE and hands it back to malloc, which then carves every
// allocation of the main arena out of it (llvmpipe's textures, the read-back
// image, the PNG rows), and keeps freed memory for the next frame instead of
// unmapping it. It used to re-execute the program with
// GLIBC_TUNABLES=glibc.malloc.hugetlb=1, which loaded and relocated the
// executable and its 37 libraries twice (23 ms and 770 page faults of every
// process, measured). Nothing happens when GEOFIG_NO_HUGE_PAGES is set, when
// GLIBC_TUNABLES already asks glibc for huge pages, under AddressSanitizer
// (its own allocator), or when the heap cannot grow.
#pragma once

namespace geofig::render {

void back_the_heap_with_huge_pages();

}  // namespace geofig::render
