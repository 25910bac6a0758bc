// SPDX-License-Identifier: BSD-3-Clause
#include "digMemory.h"

#include <cstdint>
#include <cstdio>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace dig
{

void* AllocateBuffer(std::size_t bytes)
{
  if (bytes == 0)
  {
    bytes = 1;
  }
  if (bytes < LargeBufferBytes)
  {
    if (void* p = std::malloc(bytes))
    {
      return p;
    }
    throw std::bad_alloc();
  }
  constexpr std::size_t hugePage = std::size_t(2) << 20;
  const std::size_t rounded = (bytes + hugePage - 1) / hugePage * hugePage;
  void* p = nullptr;
  if (posix_memalign(&p, hugePage, rounded) != 0 || !p)
  {
    throw std::bad_alloc();
  }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  madvise(p, rounded, MADV_HUGEPAGE); // a hint: without huge pages the memory still works
#endif
  return p;
}

void AdviseHugePages(void* buffer, std::size_t bytes) noexcept
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t hugePage = std::uintptr_t(2) << 20;
  const std::uintptr_t begin = (std::uintptr_t(buffer) + hugePage - 1) & ~(hugePage - 1);
  const std::uintptr_t end = (std::uintptr_t(buffer) + bytes) & ~(hugePage - 1);
  if (bytes >= LargeBufferBytes && end > begin)
  {
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
#else
  (void)buffer;
  (void)bytes;
#endif
}

std::string FormatBytes(double bytes)
{
  const char* units[] = { "B", "KiB", "MiB", "GiB", "TiB", "PiB" };
  int unit = 0;
  while (bytes >= 1024.0 && unit < 5)
  {
    bytes /= 1024.0;
    ++unit;
  }
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.1f %s", bytes, units[unit]);
  return buffer;
}

} // namespace dig
