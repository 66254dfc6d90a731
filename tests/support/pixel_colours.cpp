#include "support/pixel_colours.h"

namespace platefit::test {

bool isIvory(glm::vec3 c) { return c.r > 0.3f && c.r >= c.g && c.g >= c.b && c.b > 0.72f * c.r; }

bool isGold(glm::vec3 c) { return c.r > 0.3f && c.r >= c.g && c.g > c.b && c.b < 0.55f * c.r; }

bool isGreen(glm::vec3 c) { return c.g > 0.3f && c.g > 1.5f * c.r && c.g > 1.5f * c.b; }

bool isRed(glm::vec3 c) { return c.r > 0.6f && c.g < 0.45f * c.r && c.b < 0.45f * c.r; }

} // namespace platefit::test
