// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digMemory.h
 * @brief Big buffers backed by transparent huge pages, and byte counts for messages.
 *
 * On the machines this suite is measured on (Documentation/Design.md section 9), memory touched for the first
 * time costs about 13 us per 4 KiB page fault, i.e. 0.1-0.3 GB/s, and the kernel grants huge
 * pages only to regions that ask for them (/sys/kernel/mm/transparent_hugepage/enabled says
 * "madvise"). A 2 MiB-aligned region marked MADV_HUGEPAGE takes one fault per 2 MiB: measured
 * here, a 512 MiB memset runs at 0.6-11 GB/s instead of 0.1-0.2 GB/s. Every buffer the suite
 * sizes by the grid or by the voxels (image arrays, bit masks, voxel entries) is allocated here.
 * The memory is released with std::free, so VTK arrays can own it (VTK_DATA_ARRAY_FREE).
 */
#ifndef digMemory_h
#define digMemory_h

#include "DIGFiltersModule.h"

#include <cstddef>
#include <cstdlib>
#include <new>
#include <string>

namespace dig
{

/// Uninitialized memory for `bytes`, huge-page backed when big (at least LargeBufferBytes);
/// release it with std::free. Throws std::bad_alloc when the system has no memory left.
DIGFILTERS_EXPORT void* AllocateBuffer(std::size_t bytes);

/// From this size on, AllocateBuffer asks for huge pages.
constexpr std::size_t LargeBufferBytes = std::size_t(1) << 20;

/// A standard allocator over AllocateBuffer, for std::vector buffers that grow with the grid or
/// the voxel count.
template <typename T>
struct BufferAllocator
{
  using value_type = T;
  BufferAllocator() = default;
  template <typename U>
  BufferAllocator(const BufferAllocator<U>&) noexcept
  {
  }
  T* allocate(std::size_t n) { return static_cast<T*>(AllocateBuffer(n * sizeof(T))); }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }
  template <typename U>
  bool operator==(const BufferAllocator<U>&) const noexcept
  {
    return true;
  }
  template <typename U>
  bool operator!=(const BufferAllocator<U>&) const noexcept
  {
    return false;
  }
};

/// A byte count in human-readable form ("3.2 GiB"), for error messages.
DIGFILTERS_EXPORT std::string FormatBytes(double bytes);

} // namespace dig

#endif
