// The viewer's window layout as the whole-program tests see it (window pixels
// at a device pixel ratio of 1): the Controls panel on the left, the status
// line at the bottom, the 3D view in the rest (see ViewerApp::layout).
#pragma once

namespace platefit::test {

constexpr int panelWidth = 340;
constexpr int statusHeight = 30;

} // namespace platefit::test
