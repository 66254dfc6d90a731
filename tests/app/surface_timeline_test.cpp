// The CT timeline --frames prints and bench/volume_first_picture.sh reads: each
// stage once, in the order the viewer passes them, a surface counted on screen
// at the frame after it was handed over, never before it was built.
#include <doctest/doctest.h>

#include <chrono>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "app/model/surface_timeline.h"

namespace platefit {
namespace {

// The milliseconds of each "name N ms" in the summary, in its order, with the names.
std::vector<std::pair<std::string, long>> stages(const std::string& summary)
{
    std::vector<std::pair<std::string, long>> found;
    const std::regex stage("([a-z ]+) ([0-9]+) ms");
    for (auto it = std::sregex_iterator(summary.begin(), summary.end(), stage); it != std::sregex_iterator();
         ++it) {
        std::string name = (*it)[1];
        if (name.starts_with(" ")) {
            name.erase(0, 1);
        }
        found.emplace_back(name, std::stol((*it)[2]));
    }
    return found;
}

void pause() { std::this_thread::sleep_for(std::chrono::milliseconds(3)); }

} // namespace

TEST_CASE("the timeline names every stage once, in order, each no earlier than the one before")
{
    SurfaceTimeline timeline;
    CHECK(timeline.summary().empty()); // no volume opened
    timeline.opened();
    pause();
    timeline.read();
    pause();
    timeline.drawn(); // a frame with nothing new: no stage
    timeline.shown(false);
    pause();
    timeline.drawn();
    timeline.drawn(); // a second frame of the same preview changes nothing
    pause();
    timeline.shown(true);
    pause();
    timeline.drawn();
    pause();
    timeline.ready();
    const auto found = stages(timeline.summary());
    INFO(timeline.summary());
    REQUIRE(found.size() == 6);
    const std::vector<std::string> names{"volume read",     "preview built",          "preview on screen",
                                         "full mesh built", "full surface on screen", "ready to plan"};
    for (std::size_t i = 0; i < found.size(); ++i) {
        CHECK(found[i].first == names[i]);
        if (i > 0) {
            CHECK(found[i].second >= found[i - 1].second);
        }
    }
    CHECK(found[0].second >= 3); // read after the pause that followed opening
}

TEST_CASE("opening another volume starts the clock and the stages again")
{
    SurfaceTimeline timeline;
    timeline.opened();
    timeline.read();
    timeline.shown(false);
    timeline.drawn();
    timeline.opened();
    const auto found = stages(timeline.summary());
    CHECK(found.empty());
}

} // namespace platefit
