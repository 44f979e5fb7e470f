#pragma once
// Vectors on cache lines of their own: aligned to 64 bytes and padded to whole lines, so
// that data one thread writes and data another reads never share a line. Two threads of
// RenderExactFast ran no faster than one when small heap blocks did (docs/performance.md).

#include <cstddef>
#include <new>
#include <vector>

namespace cgfs {

constexpr std::size_t kCacheLine = 64;

template <typename T> struct CacheLineAllocator {
    using value_type = T;
    CacheLineAllocator() = default;
    template <typename U> CacheLineAllocator(const CacheLineAllocator<U>&) {}

    static std::size_t Bytes(std::size_t n) {
        return (n * sizeof(T) + kCacheLine - 1) / kCacheLine * kCacheLine;
    }
    T* allocate(std::size_t n) {
        return static_cast<T*>(::operator new(Bytes(n), std::align_val_t(kCacheLine)));
    }
    void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(kCacheLine)); }
    friend bool operator==(const CacheLineAllocator&, const CacheLineAllocator&) { return true; }
};

template <typename T> using CacheAlignedVector = std::vector<T, CacheLineAllocator<T>>;

} // namespace cgfs
