// Background work that must not slow the window: a thread that builds a CT's
// surface or prepares a mesh for drawing runs below normal priority, so that
// a frame drawn in software (Mesa's llvmpipe, on every core) is not starved by
// it. Threads it starts inherit the lower priority (Linux keeps it per thread).
#pragma once

namespace platefit {

// Lowers the calling thread's priority (nice 10); does nothing where it cannot.
void lowerThreadPriority();

} // namespace platefit
