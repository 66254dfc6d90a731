// A file being written flushed to disk, every so often, on a thread of its own.
// In the VM platefit is measured on, an fsync costs about 1.3 ms per MB written
// since the last one, even when the data itself has already been written out
// (the disk's cache is flushed too): 0.2 s at the end of a 147 MB STL. Flushed
// while it is written, the file's last fsync has only the tail left to wait for.
#pragma once

#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

namespace platefit {

class BackgroundFlush {
public:
    // Starts flushing fd, which must stay open until this is destroyed.
    explicit BackgroundFlush(int fd);
    ~BackgroundFlush(); // stop()

    BackgroundFlush(const BackgroundFlush&) = delete;
    BackgroundFlush& operator=(const BackgroundFlush&) = delete;

    // Stops the thread, waiting for a flush it is in, and returns the errno of
    // a flush that failed, if one did: the kernel reports a failed write once,
    // so it may have gone to this thread and not to the file's last fsync.
    std::optional<int> stop();

private:
    std::mutex m_mutex;
    std::condition_variable_any m_wake;
    std::optional<int> m_failure; // guarded by m_mutex
    std::jthread m_thread;        // last: it stops before the members it uses go
};

} // namespace platefit
