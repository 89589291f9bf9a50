#include "tests/test_utilities/allocation_counter.h"

#include <atomic>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define RCDPR_COUNT_ALLOCATIONS 0
#else
#define RCDPR_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

void Note() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if RCDPR_COUNT_ALLOCATIONS
// glibc's own allocator entry points; the definitions below take precedence over libc's.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
  Note();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  Note();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  Note();
  return __libc_realloc(pointer, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  Note();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  Note();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** result, std::size_t alignment, std::size_t size) {
  Note();
  *result = __libc_memalign(alignment, size);
  return *result != nullptr ? 0 : 12;  // ENOMEM
}
}
#endif

namespace rcdpr::test {

bool AllocationCounter::Available() { return RCDPR_COUNT_ALLOCATIONS != 0; }

void AllocationCounter::Start() {
  allocations.store(0);
  counting.store(true);
}

long AllocationCounter::Stop() {
  counting.store(false);
  return allocations.load();
}

}  // namespace rcdpr::test
