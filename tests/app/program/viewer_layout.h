// The viewer's window layout as the whole-program tests see it (window pixels
// at a device pixel ratio of 1): the Controls panel on the left, the status
// line at the bottom, the 3D view in the rest (see ViewerApp::layout).
#pragma once

namespace platefit::test {

constexpr int panelWidth = 340;
constexpr int statusHeight = 30;
// The orientation inset's square in the 3D view's lower-right corner (110 px
// and an 8 px margin; its letters are as light as the bone).
constexpr int insetCorner = 124;

} // namespace platefit::test
