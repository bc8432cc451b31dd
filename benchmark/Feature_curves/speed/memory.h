// Peak memory of one call, measured two ways for the speed benchmark
// (benchmark_speed.cpp):
//
//  - Heap: every global operator new / delete of the program is replaced by a
//    counting one (a 16-byte header before each block holds its size), which
//    keeps the bytes in use and their high-water mark.  `Heap_peak` reads the
//    peak above the bytes in use when it started.  Exact and deterministic,
//    but blind to direct malloc calls (Eigen's dynamic matrices, TBB's own
//    structures): none of the library's per-point data goes there.
//  - Resident set: before the call the freed heap is given back to the system
//    (malloc_trim) and the kernel's high-water mark is reset (writing 5 to
//    /proc/self/clear_refs, Linux >= 4.0); after it, VmHWM - VmRSS(before) is
//    the growth of the resident set, allocator overhead, thread stacks and
//    malloc'ed memory included.  Negative or zero when the mark cannot be reset.
//
// Include this header in ONE translation unit only: it defines the
// replacement operators.
#ifndef FEATURE_CURVES_SPEED_MEMORY_H
#define FEATURE_CURVES_SPEED_MEMORY_H

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <new>
#include <string>

namespace feature_curves_speed {

struct Heap_counter
{
  static std::atomic<std::int64_t>& in_use()
  {
    static std::atomic<std::int64_t> bytes{0};
    return bytes;
  }
  static std::atomic<std::int64_t>& peak()
  {
    static std::atomic<std::int64_t> bytes{0};
    return bytes;
  }
  static void allocated(std::size_t size)
  {
    const std::int64_t now = in_use().fetch_add(std::int64_t(size), std::memory_order_relaxed) + std::int64_t(size);
    std::int64_t old = peak().load(std::memory_order_relaxed);
    while (now > old && !peak().compare_exchange_weak(old, now, std::memory_order_relaxed)) {
    }
  }
  static void released(std::size_t size) { in_use().fetch_sub(std::int64_t(size), std::memory_order_relaxed); }
};

// Peak heap bytes above the level at construction.
class Heap_peak
{
public:
  Heap_peak() : m_start(Heap_counter::in_use().load())
  {
    Heap_counter::peak().store(m_start);
  }
  std::int64_t bytes() const { return std::max<std::int64_t>(0, Heap_counter::peak().load() - m_start); }

private:
  std::int64_t m_start;
};

// A field of /proc/self/status, in bytes (-1 if absent).
inline std::int64_t proc_status_bytes(const std::string& field)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, field.size() + 1, field + ":") == 0) return std::stoll(line.substr(field.size() + 1)) * 1024;
  return -1;
}

// Growth of the resident set between construction and `bytes()`.
class Resident_peak
{
public:
  Resident_peak()
  {
    malloc_trim(0);
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5" << std::flush;
    m_reset = bool(clear);
    m_start = proc_status_bytes("VmRSS");
  }
  std::int64_t bytes() const
  {
    if (!m_reset || m_start < 0) return -1;
    return proc_status_bytes("VmHWM") - m_start;
  }

private:
  bool m_reset = false;
  std::int64_t m_start = -1;
};

namespace internal {

constexpr std::size_t header = 16; // keeps malloc's 16-byte alignment

inline void* counted_allocate(std::size_t size, std::size_t alignment = header)
{
  const std::size_t offset = std::max(header, alignment);
  void* raw = alignment > header ? std::aligned_alloc(alignment, ((offset + size + alignment - 1) / alignment) * alignment)
                                 : std::malloc(offset + size);
  if (raw == nullptr) return nullptr;
  char* user = static_cast<char*>(raw) + offset;
  reinterpret_cast<std::size_t*>(user)[-1] = size;
  reinterpret_cast<std::size_t*>(user)[-2] = offset;
  Heap_counter::allocated(size);
  return user;
}

inline void counted_free(void* p)
{
  if (p == nullptr) return;
  char* user = static_cast<char*>(p);
  const std::size_t size = reinterpret_cast<std::size_t*>(user)[-1];
  const std::size_t offset = reinterpret_cast<std::size_t*>(user)[-2];
  Heap_counter::released(size);
  std::free(user - offset);
}

inline void* counted_new(std::size_t size, std::size_t alignment = header)
{
  if (size == 0) size = 1;
  for (;;) {
    if (void* p = counted_allocate(size, alignment)) return p;
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

} // namespace internal
} // namespace feature_curves_speed

// The replacement operators (all of them, so that every new meets its delete).
// Never inlined: tools that replace operator new and delete themselves
// (valgrind's memcheck and massif) must see every call, or a block allocated
// by theirs would be freed by ours.
#define FEATURE_CURVES_SPEED_REPLACEMENT __attribute__((noinline))
FEATURE_CURVES_SPEED_REPLACEMENT void* operator new(std::size_t size) { return feature_curves_speed::internal::counted_new(size); }
FEATURE_CURVES_SPEED_REPLACEMENT void* operator new[](std::size_t size) { return feature_curves_speed::internal::counted_new(size); }
FEATURE_CURVES_SPEED_REPLACEMENT void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
  try { return feature_curves_speed::internal::counted_new(size); } catch (...) { return nullptr; }
}
FEATURE_CURVES_SPEED_REPLACEMENT void* operator new[](std::size_t size, const std::nothrow_t&) noexcept
{
  try { return feature_curves_speed::internal::counted_new(size); } catch (...) { return nullptr; }
}
FEATURE_CURVES_SPEED_REPLACEMENT void* operator new(std::size_t size, std::align_val_t a)
{
  return feature_curves_speed::internal::counted_new(size, std::size_t(a));
}
FEATURE_CURVES_SPEED_REPLACEMENT void* operator new[](std::size_t size, std::align_val_t a)
{
  return feature_curves_speed::internal::counted_new(size, std::size_t(a));
}
FEATURE_CURVES_SPEED_REPLACEMENT void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept
{
  try { return feature_curves_speed::internal::counted_new(size, std::size_t(a)); } catch (...) { return nullptr; }
}
FEATURE_CURVES_SPEED_REPLACEMENT void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept
{
  try { return feature_curves_speed::internal::counted_new(size, std::size_t(a)); } catch (...) { return nullptr; }
}
FEATURE_CURVES_SPEED_REPLACEMENT void operator delete(void* p) noexcept { feature_curves_speed::internal::counted_free(p); }
FEATURE_CURVES_SPEED_REPLACEMENT void operator delete[](void* p) noexcept { feature_curves_speed::internal::counted_free(p); }
FEATURE_CURVES_SPEED_REPLACEMENT void operator delete(void* p, std::size_t) noexcept { feature_curves_speed::internal::counted_free(p); }
FEATURE_CURVES_SPEED_REPLACEMENT void operator delete[](void* p, std::size_t) noexcept { feature_curves_speed::internal::counted_free(p); }
FEATURE_CURVES_SPEED_REPLACEMENT void operator delete(void* p, const std::nothrow_t&) noexcept { feature_curves_speed::internal::counted_free(p); }
FEATURE_CURVES_SPEED_REPLACEMENT void operator delete[](void* p, const std::nothrow_t&) noexcept { feature_curves_speed::internal::counted_free(p); }
FEATURE_CURVES_SPEED_REPLACEMENT void operator delete(void* p, std::align_val_t) noexcept { feature_curves_speed::internal::counted_free(p); }
FEATURE_CURVES_SPEED_REPLACEMENT void operator delete[](void* p, std::align_val_t) noexcept { feature_curves_speed::internal::counted_free(p); }
FEATURE_CURVES_SPEED_REPLACEMENT void operator delete(void* p, std::size_t, std::align_val_t) noexcept { feature_curves_speed::internal::counted_free(p); }
FEATURE_CURVES_SPEED_REPLACEMENT void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { feature_curves_speed::internal::counted_free(p); }
FEATURE_CURVES_SPEED_REPLACEMENT void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept
{
  feature_curves_speed::internal::counted_free(p);
}
FEATURE_CURVES_SPEED_REPLACEMENT void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept
{
  feature_curves_speed::internal::counted_free(p);
}

#endif // FEATURE_CURVES_SPEED_MEMORY_H
