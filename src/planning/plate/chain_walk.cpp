// Walking a bar: each small piece turns the frame about the lateral axis by
// its arc's share of the bend, about the normal and the heading by its share
// of the in-plane turn and the twist, and moves the point along the mean of
// the headings before and after.
#include "planning/plate/detail/chain_walk.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "mesh/unit_vector.h"

namespace platefit {

namespace {

constexpr float kPiece = 0.25f; // mm

} // namespace

std::vector<PlateFrame> walkBar(const PlateFrame& start, const ChainBar& bar, float bendSign, float inplane,
                                float twist)
{
    std::vector<PlateFrame> frames{start};
    if (!(bar.length > 0.0f)) {
        return frames;
    }
    PlateFrame at = start;
    for (std::size_t k = 0; k < bar.turns.size(); ++k) {
        const float length = bar.arcLength(k);
        if (!(length > 0.0f)) {
            continue;
        }
        const int pieces = std::max(1, int(std::ceil(length / kPiece)));
        const float step = length / float(pieces);
        const float bend = bar.turns[k] / float(pieces), share = step / bar.length;
        for (int i = 0; i < pieces; ++i) {
            const glm::vec3 lateral = bendSign * glm::cross(at.d, at.n);
            const glm::quat turn = glm::angleAxis(bend, lateral) * glm::angleAxis(share * inplane, at.n) *
                                   glm::angleAxis(share * twist, at.d);
            const glm::vec3 d = glm::normalize(turn * at.d);
            const glm::vec3 n = glm::normalize(turn * at.n);
            at.p += step * glm::normalize(at.d + d);
            at.d = d;
            at.n = glm::normalize(perpendicularTo(n, d));
            frames.push_back(at);
        }
    }
    return frames;
}

float inplaneRoom(const ChainBar& bar, float radius)
{
    float room = bar.length / radius;
    for (std::size_t k = 0; k < bar.turns.size(); ++k) {
        const float length = bar.arcLength(k);
        if (length > 0.0f) {
            const float bent = std::abs(bar.turns[k]) / length, most = 1.0f / radius;
            room = std::min(room, bar.length * std::sqrt(std::max(0.0f, most * most - bent * bent)));
        }
    }
    return room;
}

} // namespace platefit
