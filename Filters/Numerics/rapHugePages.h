/**
 * @file    rapHugePages.h
 * @brief   Memory for vtkRAP's big arrays with cheap first touch.
 *
 * On big meshes the largest single cost of the mesh, curvature and solver
 * code is the first touch of fresh memory: 4 KiB page faults, measured at
 * about 4.6 s/GiB on the 2-core virtual machines we run on, against about
 * 0.1 s/GiB with transparent huge pages. These helpers ask Linux for huge
 * pages behind big fresh buffers (madvise, advice only: values are never
 * affected, and elsewhere they are plain allocations).
 */
#ifndef rapHugePages_h
#define rapHugePages_h

#include "vtkRAPFiltersModule.h" // for export macro

#include <Eigen/Core> // for EIGEN_VERSION_AT_LEAST

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <vector>

namespace rap
{

/**
 * Memory for big arrays, 2 MiB-aligned and rounded up to whole 2 MiB when it
 * is 256 KiB or more, with AdviseHugePages on all of it; plain malloc below.
 * Release it with free() (so that vtkDataArray::SetArray can own it with
 * VTK_DATA_ARRAY_FREE). Throws std::bad_alloc when out of memory.
 */
VTKRAPFILTERS_EXPORT void* AllocateHuge(size_t bytes);

/**
 * An allocator (the std::allocator interface) on AllocateHuge, for the
 * internal arrays of the mesh, the curvature code and the solvers, whose first touch
 * (page faults) is then cheap. Blocks are released with free().
 */
template <class T>
struct HugePageAllocator
{
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept
  {
  }
  T* allocate(size_t n) { return static_cast<T*>(AllocateHuge(n * sizeof(T))); }
  void deallocate(T* p, size_t) noexcept { std::free(p); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept
  {
    return true;
  }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept
  {
    return false;
  }
};

/** A std::vector in AllocateHuge memory. */
template <class T>
using BigVector = std::vector<T, HugePageAllocator<T>>;

/**
 * Ask for transparent huge pages behind a big buffer that has not been
 * touched yet (Linux madvise MADV_HUGEPAGE on the 2 MiB-aligned part of
 * [data, data + bytes); nothing elsewhere or when that part is empty). The
 * first touch of fresh memory is the largest cost of the mesh and curvature
 * code on big meshes (several seconds per GiB on virtual machines, in 4 KiB
 * page faults); huge pages take a small fraction of that. Values are not
 * affected.
 */
VTKRAPFILTERS_EXPORT void AdviseHugePages(void* data, size_t bytes);

/**
 * Hand the memory that the allocator holds free back to the system (glibc's
 * malloc_trim; nothing elsewhere). glibc keeps freed blocks under its mmap
 * threshold, which rises to 32 MiB as big blocks are freed, in its heaps,
 * still resident: on a 1M-vertex chain several hundred MiB of them sat
 * beside the stripe solve's fresh (mmapped) matrices at its peak. Called
 * where a big solve has just freed its hierarchy, before the next big
 * allocations; values are not affected.
 */
VTKRAPFILTERS_EXPORT void ReleaseFreeMemory();

/**
 * For vectors with the ordinary allocator (the points and triangles handed to
 * SurfaceMesh::Build, CurvatureField): values.resize(n) (old values are not
 * kept), with AdviseHugePages on fresh
 * storage: when the vector has to grow, it gets new untouched memory first.
 */
template <class T, class A>
void ResizeFresh(std::vector<T, A>& values, size_t n)
{
  if (values.capacity() < n)
  {
    std::vector<T, A>().swap(values);
    values.reserve(n);
    AdviseHugePages(values.data(), n * sizeof(T));
  }
  values.resize(n);
}

/** values.assign(n, value), with the same fresh storage as ResizeFresh. */
template <class T, class A>
void AssignFresh(std::vector<T, A>& values, size_t n, const T& value)
{
  if (values.capacity() < n)
  {
    std::vector<T, A>().swap(values);
    values.reserve(n);
    AdviseHugePages(values.data(), n * sizeof(T));
  }
  values.assign(n, value);
}

/** Reserve room for n values, with AdviseHugePages when that allocates. */
template <class T, class A>
void ReserveFresh(std::vector<T, A>& values, size_t n)
{
  if (values.capacity() < n)
  {
    std::vector<T, A> fresh;
    fresh.reserve(n);
    AdviseHugePages(fresh.data(), n * sizeof(T));
    fresh.insert(fresh.end(), values.begin(), values.end());
    values.swap(fresh);
  }
}

/**
 * For Eigen dense vectors (and anything with resize, size and data):
 * v.resize(n), with AdviseHugePages on the storage when it is new (a size
 * change; Eigen then allocates without initialising, and old values are not
 * kept).
 */
template <class Dense, class Index>
void ResizeFreshDense(Dense& v, Index n)
{
  if (static_cast<size_t>(v.size()) != static_cast<size_t>(n))
  {
    v.resize(n);
    AdviseHugePages(v.data(), static_cast<size_t>(n) * sizeof(*v.data()));
  }
}

/**
 * For Eigen sparse matrices: room for exactly `entries` stored entries (as
 * resizeNonZeros: the values and inner indices; old entries are not kept,
 * the outer index is left as it is), in fresh memory with AdviseHugePages on
 * it before anything touches it, and left unwritten for the caller to fill.
 * Eigen's own allocation (new Scalar[n]) value-initialises std::complex
 * values, so the first touch of a big matrix was a zero fill in 4 KiB page
 * faults before any advice could act: half of the orient stage's page
 * faults at 100k vertices. The storage is handed to the matrix through the
 * storage's swap, and Eigen releases it as its own (delete[] of a trivially
 * destructible type, matching operator new[]: Eigen 3.4's CompressedStorage;
 * later versions, which free through their aligned allocator, take Eigen's
 * own allocation, resizeNonZeros).
 */
template <class SparseMatrix>
void ResizeFreshEntries(SparseMatrix& m, std::ptrdiff_t entries)
{
#if EIGEN_VERSION_AT_LEAST(3, 4, 90)
  // Later Eigen releases the storage through its own aligned allocator, which
  // raw operator new[] would not match: Eigen's own allocation there.
  m.resizeNonZeros(entries);
  AdviseHugePages(m.valuePtr(), static_cast<size_t>(entries) * sizeof(*m.valuePtr()));
  AdviseHugePages(m.innerIndexPtr(), static_cast<size_t>(entries) * sizeof(*m.innerIndexPtr()));
#else
  using Storage = typename std::remove_reference<decltype(m.data())>::type;
  using Scalar = typename SparseMatrix::Scalar;
  using StorageIndex = typename SparseMatrix::StorageIndex;
  static_assert(std::is_trivially_destructible<Scalar>::value &&
      std::is_trivially_destructible<StorageIndex>::value,
    "delete[] of the raw storage must not run destructors");
  // A storage (Eigen's CompressedStorage) whose arrays come from raw
  // operator new[], which does not initialise them.
  struct Fresh : Storage
  {
    explicit Fresh(std::ptrdiff_t n)
    {
      const size_t count = static_cast<size_t>(n > 0 ? n : 0);
      void* values = ::operator new[](count * sizeof(Scalar));
      void* indices = nullptr;
      try
      {
        indices = ::operator new[](count * sizeof(StorageIndex));
      }
      catch (...)
      {
        ::operator delete[](values);
        throw;
      }
      AdviseHugePages(values, count * sizeof(Scalar));
      AdviseHugePages(indices, count * sizeof(StorageIndex));
      this->m_values = static_cast<Scalar*>(values);
      this->m_indices = static_cast<StorageIndex*>(indices);
      this->m_size = n;
      this->m_allocatedSize = n;
    }
  };
  Fresh fresh(entries);
  m.data().swap(fresh); // fresh now holds the old arrays and releases them
#endif
}

} // namespace rap

#endif
