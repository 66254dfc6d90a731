// Ordering a layout for laying: the root, then runs outward, breadth first,
// so that every run starts at a vertex already placed.
#include "planning/plate/detail/layout_runs.h"

#include <cmath>
#include <deque>
#include <limits>

namespace platefit {

namespace {

// Two bars go on in one direction when their directions differ by less than this.
constexpr float kSameDirection = 1e-3f; // radians

float angleOf(const glm::vec2& v) { return std::atan2(v.y, v.x); }

float turnBetween(float a, float b) { return std::abs(std::remainder(a - b, 2.0f * 3.14159265f)); }

} // namespace

int portOfBar(const PlateLayout& layout, int vertex, int bar)
{
    int rank = 0;
    for (int b = 0; b < bar; ++b) {
        rank += layout.bars[std::size_t(b)][0] == vertex || layout.bars[std::size_t(b)][1] == vertex;
    }
    return rank;
}

LayoutPlan planLayout(const PlateLayout& layout)
{
    LayoutPlan plan;
    float nearest = std::numeric_limits<float>::max();
    for (int v = 0; v < layout.vertices(); ++v) {
        const float d = glm::length(layout.vertex(v));
        if (d < nearest - 1e-4f) {
            nearest = d;
            plan.root = v;
        }
    }
    std::vector<char> placed(std::size_t(layout.vertices()), 0);
    std::vector<char> used(layout.bars.size(), 0);
    placed[std::size_t(plan.root)] = 1;
    // The other end of bar b from v, when b is unused and leads to an unplaced vertex.
    const auto onward = [&](int v, std::size_t b) {
        const std::array<int, 2>& bar = layout.bars[b];
        const int other = bar[0] == v ? bar[1] : bar[1] == v ? bar[0] : -1;
        return used[b] || other < 0 || placed[std::size_t(other)] ? -1 : other;
    };
    std::deque<int> starts{plan.root};
    while (!starts.empty()) {
        const int from = starts.front();
        starts.pop_front();
        for (std::size_t b = 0; b < layout.bars.size(); ++b) {
            int next = onward(from, b);
            if (next < 0) {
                continue;
            }
            LayoutRun run{{from}, {}, {}, angleOf(layout.vertex(next) - layout.vertex(from))};
            std::size_t bar = b;
            while (next >= 0) {
                const int at = run.vertices.back();
                used[bar] = 1;
                placed[std::size_t(next)] = 1;
                run.vertices.push_back(next);
                run.bars.push_back(int(bar));
                run.pitches.push_back(glm::distance(layout.vertex(at), layout.vertex(next)));
                starts.push_back(next);
                // Goes on through `next` along a bar in the run's direction, if one is there.
                const int through = next;
                next = -1;
                for (std::size_t c = 0; c < layout.bars.size(); ++c) {
                    const int after = onward(through, c);
                    if (after >= 0 && turnBetween(angleOf(layout.vertex(after) - layout.vertex(through)),
                                                  run.angle) < kSameDirection) {
                        next = after;
                        bar = c;
                        break;
                    }
                }
            }
            plan.runs.push_back(std::move(run));
        }
    }
    return plan;
}

} // namespace platefit
