// The viewer: opens the window and runs until it is closed (or for --frames N).
#pragma once

#include "app/window/viewer_options.h"

namespace platefit {

// Returns the process exit code.
int runViewer(const ViewerOptions& options);

} // namespace platefit
