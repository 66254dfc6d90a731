// Aiming a dragged arm. Its bars turn in the plate's plane toward the heading
// of its path, from the port of the ring the arm leaves, so an end ring laid
// on a path traced straight through the marker lands short of it (about half
// way on Y5's arms, whose bars are 1 mm between rings of 5 mm). The path is
// aimed past the marker instead, turned about the ring the arm leaves in that
// ring's plane, until the end ring lands on the marker, or as near as the
// bars can turn.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <glm/gtc/quaternion.hpp>

#include "mesh/unit_vector.h"

namespace platefit {

inline constexpr int kArmAimRounds = 5;
inline constexpr float kArmAimTolerance = 1e-4f; // radians: under a micrometre at the end of a 6 mm arm
inline constexpr float kArmAimMostTurn = 0.8f;   // radians past the marker at most (about 45 degrees)
// The end ring follows a turn of the aim by at least this share of it while its bars can still turn.
inline constexpr float kArmAimLeastFollow = 0.05f;

// `lay(through)` lays the arm with its path traced through `through` and
// gives back a pair: the result, and where the arm's end ring landed (empty
// when it could not be laid). Returns the result whose end ring is turned
// least from the marker, seen from `pivot` about `normal`, found by secant
// steps on the angle the path is aimed past the marker.
template <class Lay>
auto aimArm(const glm::vec3& marker, const glm::vec3& pivot, const glm::vec3& normal, Lay lay)
{
    const glm::vec3 toMarker = perpendicularTo(marker - pivot, normal);
    const auto missOf = [&](const glm::vec3& end) {
        return signedAngle(perpendicularTo(end - pivot, normal), toMarker, normal);
    };
    auto [best, end] = lay(marker);
    if (!end) {
        return std::move(best);
    }
    float turn = 0.0f, miss = missOf(*end), bestMiss = miss;
    float lastTurn = 0.0f, lastMiss = 0.0f;
    for (int round = 0; round < kArmAimRounds && std::abs(miss) > kArmAimTolerance; ++round) {
        // The first step turns by the miss (the ring lags the path); later ones
        // along the secant, while the ring still follows the aim: where it
        // does not, the bars turn no further (or the bone holds them).
        const float slope = round == 0 ? -1.0f : (miss - lastMiss) / (turn - lastTurn);
        if (!(slope < -kArmAimLeastFollow)) {
            break;
        }
        lastTurn = turn;
        lastMiss = miss;
        turn = std::clamp(turn - miss / slope, -kArmAimMostTurn, kArmAimMostTurn);
        if (std::abs(turn - lastTurn) < kArmAimTolerance) {
            break;
        }
        auto [tried, triedEnd] = lay(pivot + glm::angleAxis(turn, normal) * (marker - pivot));
        if (!triedEnd) {
            break;
        }
        miss = missOf(*triedEnd);
        if (std::abs(miss) < std::abs(bestMiss)) {
            best = std::move(tried);
            bestMiss = miss;
        }
    }
    return std::move(best);
}

} // namespace platefit
