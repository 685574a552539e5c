// sgv: crystallographic groups from versors, exported as animated 3D scenes.
#include <malloc.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "run.hpp"
#include "sgv/memory.hpp"

namespace {

// One export allocates ~10-20 MB in many small pieces, first touched once each; in a VM every 4 KiB page
// fault is costly (they were a third of `sgv export 227`'s CPU time, docs/performance.md). So the heap grows
// by 32 MiB at a time, big arrays come from it too (not from an mmap of their own, unmapped on free), and its
// first 32 MiB are advised to transparent huge pages (as glibc's tunable glibc.malloc.hugetlb=1 would do).
void prepare_heap() {
  constexpr int kPad = 32 << 20;
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  mallopt(M_TOP_PAD, kPad);
  mallopt(M_MMAP_THRESHOLD, kPad);
  mallopt(M_TRIM_THRESHOLD, 2 * kPad);
  constexpr std::size_t kProbe = 1 << 20;  // more than the initial heap holds: grows it by the pad
  void* probe = std::malloc(kProbe);
  if (probe == nullptr) return;
  const auto at = reinterpret_cast<std::uintptr_t>(probe);
  std::free(probe);  // back into the top of the heap, where the next allocations start
  // A huge page needs a whole untouched 2 MiB block: the heap up to the first block past the page malloc
  // touched behind the probe (the top chunk's header) goes to an allocation that is never touched (so never
  // backed by memory), and the blocks after it are advised.
  const std::uintptr_t block = (at + kProbe + 4096 + kHuge - 1) & ~(kHuge - 1);
  // Kept for the process's life; volatile, or the compiler drops a malloc whose result is never read.
  static void* volatile spacer = nullptr;
  if (block - at > 64) spacer = std::malloc(block - at - 64);
  (void)spacer;
  const auto top = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  if (top > block) sgv::advise_huge_pages(reinterpret_cast<const void*>(block), top - block);
}

}  // namespace

int main(int argc, char** argv) {
  prepare_heap();
  sgv::cli::leave_scene_to_exit();
  return sgv::cli::run(argc, argv);
}
