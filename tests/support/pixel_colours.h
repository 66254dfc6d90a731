// The colour classes of platefit's pictures, for tests that read pixels back
// (colours in [0, 1]).
#pragma once

#include <glm/glm.hpp>

namespace platefit::test {

bool isIvory(glm::vec3 c); // the bone: bright, warm, nearly grey
bool isGold(glm::vec3 c);  // plates: warm and saturated
bool isGreen(glm::vec3 c); // markers
bool isRed(glm::vec3 c);   // fracture lines

} // namespace platefit::test
