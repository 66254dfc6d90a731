// Flushing a file while it is written (see background_flush.h).
#include "core/background_flush.h"

#include <cerrno>
#include <chrono>

#include <unistd.h>

namespace platefit {

namespace {

// Often enough that little is left for the last fsync, seldom enough that the
// flushes cost nothing next to writing.
constexpr std::chrono::milliseconds kFlushInterval{20};

} // namespace

BackgroundFlush::BackgroundFlush(int fd)
    : m_thread([this, fd](std::stop_token stopping) {
          std::unique_lock lock(m_mutex);
          while (!stopping.stop_requested()) {
              lock.unlock();
              const bool flushed = ::fdatasync(fd) == 0;
              const int error = errno;
              lock.lock();
              if (!flushed && !m_failure) {
                  m_failure = error;
              }
              m_wake.wait_for(lock, stopping, kFlushInterval, [] { return false; });
          }
      })
{
}

BackgroundFlush::~BackgroundFlush() { stop(); }

std::optional<int> BackgroundFlush::stop()
{
    if (m_thread.joinable()) {
        m_thread.request_stop();
        m_thread.join();
    }
    const std::lock_guard lock(m_mutex);
    return m_failure;
}

} // namespace platefit
