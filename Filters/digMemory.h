// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digMemory.h
 * @brief Big buffers backed by transparent huge pages, and byte counts for messages.
 *
 * Why: memory touched for the first time is slow on virtual machines (a page fault per 4 KiB),
 * and kernels whose transparent huge pages are set to "madvise" grant them only to regions that
 * ask. A 2 MiB-aligned region marked MADV_HUGEPAGE takes one fault per 2 MiB instead (the
 * measurements are in Documentation/Design.md section 9 and Testing/Benchmarks/RESULTS.md).
 * Every buffer the suite sizes by the grid or by the voxels (image arrays, bit masks, voxel
 * entries) is allocated here.
 * The memory is released with std::free, so VTK arrays can own it (VTK_DATA_ARRAY_FREE).
 */
#ifndef digMemory_h
#define digMemory_h

#include "DIGFiltersModule.h"

#include <cstddef>
#include <cstdlib>
#include <new>
#include <string>
#include <utility>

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

/// BufferAllocator whose vectors leave new elements of trivial types uninitialized
/// (`resize` does not zero them), for buffers that a parallel pass writes in full anyway.
template <typename T>
struct UninitializedBufferAllocator : BufferAllocator<T>
{
  template <typename U>
  struct rebind
  {
    using other = UninitializedBufferAllocator<U>;
  };
  UninitializedBufferAllocator() = default;
  template <typename U>
  UninitializedBufferAllocator(const UninitializedBufferAllocator<U>&) noexcept
  {
  }
  template <typename U>
  void construct(U* p) noexcept
  {
    ::new (static_cast<void*>(p)) U; // default-initialized: no write for trivial types
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// Marks the whole huge pages inside [buffer, buffer + bytes) MADV_HUGEPAGE (a hint, ignored
/// where not supported). For big std::vector buffers, which the heap maps as regions of their
/// own: called after `reserve` and before the elements are first written, it gives them the
/// huge pages that AllocateBuffer's buffers get.
DIGFILTERS_EXPORT void AdviseHugePages(void* buffer, std::size_t bytes) noexcept;

/// Reserves room for `n` elements in `v`, on huge pages when big (AdviseHugePages).
template <typename Vector>
void ReserveOnHugePages(Vector& v, std::size_t n)
{
  const bool grows = n > v.capacity();
  v.reserve(n);
  if (grows)
  {
    AdviseHugePages(v.data(), n * sizeof(typename Vector::value_type));
  }
}

/// Resizes `v` to `n` elements, on huge pages when big (ReserveOnHugePages first).
template <typename Vector>
void ResizeOnHugePages(Vector& v, std::size_t n)
{
  ReserveOnHugePages(v, n);
  v.resize(n);
}

/// A byte count in human-readable form ("3.2 GiB"), for error messages.
DIGFILTERS_EXPORT std::string FormatBytes(double bytes);

} // namespace dig

#endif
