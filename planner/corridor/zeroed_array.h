#pragma once
// An array of n zeros from calloc: a block above glibc's mmap threshold (128 KB to 32 MB, raised to the largest
// block freed) is fresh zero pages, taken on first touch, so that a search that visits a part of a big grid pays
// for that part only, in time and in memory; a smaller block comes from the heap, cleared, and is warm.
// (Mapping every block fresh was measured slower on the 50 m maps: the page faults cost more than the clearing.)
#include <cstddef>
#include <cstdlib>
#include <new>

namespace stride {

template <class T>
class ZeroedArray {
 public:
  explicit ZeroedArray(size_t n) : p_(static_cast<T*>(std::calloc(n ? n : 1, sizeof(T)))) {
    if (!p_) throw std::bad_alloc();
  }
  ~ZeroedArray() { std::free(p_); }
  ZeroedArray(const ZeroedArray&) = delete;
  ZeroedArray& operator=(const ZeroedArray&) = delete;
  T& operator[](size_t i) const { return p_[i]; }

 private:
  T* p_;
};

}  // namespace stride
