#include "tests/test_utilities/allocation_counter.h"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {

std::atomic<bool> g_armed{false};
std::atomic<int64_t> g_count{0};

void NoteAllocation() {
  if (g_armed.load(std::memory_order_relaxed)) g_count.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)

// AddressSanitizer owns malloc; it reports every allocation (malloc and operator new alike) to
// these hooks.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {

void MallocHook(const volatile void*, size_t) { NoteAllocation(); }
void FreeHook(const volatile void*) {}
[[maybe_unused]] const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(&MallocHook, &FreeHook);

void* RawMalloc(size_t size) { return std::malloc(size); }
void RawFree(void* pointer) { std::free(pointer); }
void NoteNew() {}

}  // namespace

#else

// glibc supports replacing malloc: defining malloc, calloc, realloc and free here routes every
// allocation of the process (Eigen's included) through them, and they forward to glibc's own.
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* pointer, size_t size);
void __libc_free(void* pointer);

void* malloc(size_t size) {
  NoteAllocation();
  return __libc_malloc(size);
}
void* calloc(size_t count, size_t size) {
  NoteAllocation();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, size_t size) {
  NoteAllocation();
  return __libc_realloc(pointer, size);
}
void free(void* pointer) { __libc_free(pointer); }
}

namespace {

void* RawMalloc(size_t size) { return __libc_malloc(size); }
void RawFree(void* pointer) { __libc_free(pointer); }
void NoteNew() { NoteAllocation(); }

}  // namespace

#endif

namespace {

void* CountedNew(size_t size) {
  NoteNew();
  if (void* pointer = RawMalloc(size == 0 ? 1 : size)) return pointer;
  throw std::bad_alloc();
}

void* CountedAlignedNew(size_t size, std::align_val_t alignment) {
  NoteNew();
  const auto align = static_cast<size_t>(alignment);
  // Over-allocate and keep the raw pointer just below the aligned block.
  void* raw = RawMalloc(size + align + sizeof(void*));
  if (raw == nullptr) throw std::bad_alloc();
  const auto address = reinterpret_cast<uintptr_t>(raw) + sizeof(void*);
  void* aligned = reinterpret_cast<void*>((address + align - 1) & ~(uintptr_t{align} - 1));
  static_cast<void**>(aligned)[-1] = raw;
  return aligned;
}

void AlignedDelete(void* pointer) {
  if (pointer != nullptr) RawFree(static_cast<void**>(pointer)[-1]);
}

}  // namespace

void* operator new(size_t size) { return CountedNew(size); }
void* operator new[](size_t size) { return CountedNew(size); }
void* operator new(size_t size, const std::nothrow_t&) noexcept {
  NoteNew();
  return RawMalloc(size == 0 ? 1 : size);
}
void* operator new[](size_t size, const std::nothrow_t&) noexcept {
  NoteNew();
  return RawMalloc(size == 0 ? 1 : size);
}
void* operator new(size_t size, std::align_val_t alignment) { return CountedAlignedNew(size, alignment); }
void* operator new[](size_t size, std::align_val_t alignment) { return CountedAlignedNew(size, alignment); }
void operator delete(void* pointer) noexcept { RawFree(pointer); }
void operator delete[](void* pointer) noexcept { RawFree(pointer); }
void operator delete(void* pointer, size_t) noexcept { RawFree(pointer); }
void operator delete[](void* pointer, size_t) noexcept { RawFree(pointer); }
void operator delete(void* pointer, std::align_val_t) noexcept { AlignedDelete(pointer); }
void operator delete[](void* pointer, std::align_val_t) noexcept { AlignedDelete(pointer); }
void operator delete(void* pointer, size_t, std::align_val_t) noexcept { AlignedDelete(pointer); }
void operator delete[](void* pointer, size_t, std::align_val_t) noexcept { AlignedDelete(pointer); }

namespace rcdpr::test {

AllocationCounter::AllocationCounter() {
  g_count.store(0);
  g_armed.store(true);
}

AllocationCounter::~AllocationCounter() { g_armed.store(false); }

int64_t AllocationCounter::count() const { return g_count.load(); }

}  // namespace rcdpr::test
