// The calling thread's priority lowered (see thread_priority.h).
#include "core/thread_priority.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace platefit {

void lowerThreadPriority()
{
    constexpr int background = 10;
    // Linux's nice value is the thread's: this thread's id, not the process's.
    const auto thread = static_cast<id_t>(::syscall(SYS_gettid));
    if (::getpriority(PRIO_PROCESS, thread) < background) {
        (void)::setpriority(PRIO_PROCESS, thread, background); // a hint: failing leaves the priority as it was
    }
}

} // namespace platefit
