// Prefaulting large arrays (see page_prefault.h).
#include "core/page_prefault.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace platefit {

void prefaultPages([[maybe_unused]] void* data, [[maybe_unused]] std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    // Below a few hundred pages the faults cost less than the system calls.
    constexpr std::size_t kMinBytes = std::size_t{1} << 20;
    constexpr std::uintptr_t kPage = 4096;
    if (!data || bytes < kMinBytes) {
        return;
    }
    // Only pages wholly inside the range: the rest may belong to other objects.
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kPage - 1);
    if (end <= begin) {
        return;
    }
    void* start = reinterpret_cast<void*>(begin);
    const std::size_t length = end - begin;
    // Both are hints: an older kernel refuses them and the pages fault as usual.
    ::madvise(start, length, MADV_HUGEPAGE);
    ::madvise(start, length, MADV_POPULATE_WRITE);
#endif
}

} // namespace platefit
