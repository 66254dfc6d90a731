// Large arrays faulted in with one call instead of one page at a time.
// In the VM platefit is measured on, a first write to a fresh 4 KiB page costs
// ~15 us: loading a 1.6 M-triangle STL spent more time in page faults than in
// reading, welding and normals together. Asking the kernel to populate the
// range (on huge pages where it allows) costs ~0.3 ms per 1 MB instead.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace platefit {

// Populates the whole pages inside [data, data + bytes) for writing; contents
// are kept. Does nothing for small ranges or where the kernel cannot.
void prefaultPages(void* data, std::size_t bytes);

// reserve(count), then the new storage is faulted in at once.
template <class T> void reservePrefaulted(std::vector<T>& values, std::size_t count)
{
    values.reserve(count);
    prefaultPages(values.data(), values.capacity() * sizeof(T));
}

// Room for `more` values after the present ones: when there is not, the
// capacity at least doubles and the new storage is faulted in at once.
template <class T> void growPrefaulted(std::vector<T>& values, std::size_t more)
{
    if (values.size() + more > values.capacity()) {
        reservePrefaulted(values, std::max(2 * values.capacity(), values.size() + more));
    }
}

} // namespace platefit
