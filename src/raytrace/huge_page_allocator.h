// A std::allocator for the accelerator's big arrays (wide nodes, primitive data) that asks Linux
// for transparent huge pages where they are opt-in (/sys/kernel/mm/transparent_hugepage/enabled
// = madvise, as on the development VM): at 10⁶ spheres the traversal touches ~50 MB at random,
// far beyond what 4 KiB pages' TLB entries cover, and each TLB miss is a page walk in the ray's
// dependent chain. Elsewhere, and for small arrays, it is plain operator new.
#pragma once

#include <cstddef>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace cglab::raytrace {

template <typename T> struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;

  HugePageAllocator() = default;
  template <typename U> HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
#if defined(__linux__)
    if (bytes >= kHugePage) {
      const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
      void* p = ::operator new (rounded, std::align_val_t{kHugePage});
      madvise(p, rounded, MADV_HUGEPAGE);  // advice only: a refusal leaves ordinary pages
      return static_cast<T*>(p);
    }
#endif
    return static_cast<T*>(::operator new (bytes, std::align_val_t{alignof(T) > 64 ? alignof(T) : 64}));
  }
  void deallocate(T* p, std::size_t n) {
#if defined(__linux__)
    if (n * sizeof(T) >= kHugePage) {
      ::operator delete (p, std::align_val_t{kHugePage});
      return;
    }
#endif
    (void)n;
    ::operator delete (p, std::align_val_t{alignof(T) > 64 ? alignof(T) : 64});
  }
  template <typename U> bool operator==(const HugePageAllocator<U>&) const { return true; }
};

}  // namespace cglab::raytrace
