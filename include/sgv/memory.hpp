// Big arrays filled once (a million atoms' instances and their glTF attributes): backed by 2 MiB transparent
// huge pages where the kernel allows it (THP mode "madvise", Debian's default), so that their first touch
// takes 512 times fewer page faults. Measured on a 50x50x50 rock-salt export (1,030,301 atoms): 1.14 s -> 0.5
// s wall, most of it page faults (docs/performance.md). Only a hint: nothing changes where the kernel says
// no. Header-only and below every stage: the structure's atom copies, the scene's instances, the glTF arrays
// and the CLI's heap use it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace sgv {

inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  const auto at = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (at + kHuge - 1) & ~(kHuge - 1), end = (at + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// After reserve(): the whole capacity.
template <typename T>
void advise_huge_pages(const std::vector<T>& v) {
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace sgv
