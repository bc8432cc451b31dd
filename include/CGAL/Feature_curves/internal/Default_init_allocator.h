// SPDX-License-Identifier: GPL-3.0-or-later
// An allocator that leaves new elements of trivial types uninitialised
// (resize() and the size constructor do not zero them), for the large
// arrays of integers that parallel loops then fill.  Zeroing them first
// made one thread touch, hence fault in, every page: about 0.5 ms per
// megabyte on the virtual machines measured, a serial part of phase 1 of
// some 10 ms on 173k points.  Filled in parallel, the pages fault in on
// the threads that write them.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_DEFAULT_INIT_ALLOCATOR_H
#define CGAL_FEATURE_CURVES_INTERNAL_DEFAULT_INIT_ALLOCATOR_H

#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

template <class T, class Base = std::allocator<T>>
class Default_init_allocator : public Base
{
  typedef std::allocator_traits<Base> Traits;

public:
  template <class U>
  struct rebind
  {
    typedef Default_init_allocator<U, typename Traits::template rebind_alloc<U>> other;
  };

  using Base::Base;
  Default_init_allocator() = default;
  template <class U, class B>
  Default_init_allocator(const Default_init_allocator<U, B>& other) : Base(other)
  {}

  // Value-initialisation becomes default-initialisation; any other
  // construction is forwarded.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value)
  {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args)
  {
    Traits::construct(static_cast<Base&>(*this), p, std::forward<Args>(args)...);
  }
};

// A vector whose resize() leaves new integers uninitialised.
template <class T>
using Uninitialized_vector = std::vector<T, Default_init_allocator<T>>;

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_DEFAULT_INIT_ALLOCATOR_H
