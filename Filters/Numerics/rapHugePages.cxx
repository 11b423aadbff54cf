#include "rapHugePages.h"

#include <cstdint>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace rap
{

void AdviseHugePages(void* data, size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr uintptr_t huge = uintptr_t(2) << 20;
  if (!data || bytes < huge)
  {
    return;
  }
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + huge - 1) & ~(huge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(huge - 1);
  if (end > begin)
  {
    // Advice only: on failure the memory simply gets ordinary pages.
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
#else
  (void)data;
  (void)bytes;
#endif
}

void* AllocateHuge(size_t bytes)
{
  void* memory = nullptr;
#if defined(__linux__)
  constexpr size_t huge = size_t(2) << 20;
  if (bytes >= (size_t(256) << 10))
  {
    const size_t rounded = (bytes + huge - 1) & ~(huge - 1);
    if (posix_memalign(&memory, huge, rounded) != 0)
    {
      memory = nullptr;
    }
    AdviseHugePages(memory, rounded);
  }
  else
#endif
  {
    memory = std::malloc(bytes > 0 ? bytes : 1);
  }
  if (!memory)
  {
    throw std::bad_alloc();
  }
  return memory;
}

void ReleaseFreeMemory()
{
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

} // namespace rap
