// How long work says how far it is: reading a volume, its isosurface, loading
// a large mesh, an export of many plates, the report's pictures. The work
// names its stage ("isosurface") and the fraction of it done; whoever waits
// shows it (the CLI's line on a terminal, the viewer's status bar) and may ask
// volume work to stop. Work nobody watches is given no Progress (nullptr).
#pragma once

#include <string_view>

namespace platefit {

class Progress {
public:
    virtual ~Progress() = default;

    // fraction in [0, 1] of the named stage. Work calls it from one thread at a
    // time (not always the thread that started it), often: an implementation
    // keeps it cheap.
    virtual void report(std::string_view stage, double fraction) = 0;
    // True once whoever waits no longer wants the result: volume work stops at
    // its next check and fails as cancelled.
    virtual bool cancelled() const { return false; }
};

// The work's side: a Progress that may be absent.
inline void reportProgress(Progress* progress, std::string_view stage, double fraction)
{
    if (progress != nullptr) {
        progress->report(stage, fraction);
    }
}

inline bool progressCancelled(const Progress* progress) { return progress != nullptr && progress->cancelled(); }

} // namespace platefit
