// `platefit fragments`: the bone's connected pieces, each a fragment the
// surgeon may move back into place (`platefit reduce`), largest first.
#include <iomanip>
#include <sstream>

#include "cli/arguments.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/detail/input_surface.h"
#include "cli/detail/json_output.h"
#include "cli/detail/split_option.h"
#include "planning/pipeline/exit_codes.h"
#include "planning/fragments/fragments.h"

namespace platefit {

std::string_view fragmentsUsage()
{
    static const std::string usage =
        R"(usage: platefit fragments --mesh FILE [--split X,Y,Z:X,Y,Z[:...]] [--json FRAGMENTS.json] [options]

Lists the bone's fragments: its connected pieces, numbered from 1, the largest
(most triangles) first, each with its triangles, surface area, volume (of a
closed piece) and bounding box in mm. A displaced fracture in a CT or an STL
usually gives separate pieces; 'platefit reduce' moves them back. A CT volume's
small pieces are dropped unless --all-pieces: the pieces kept are the fragments.

)" + surfaceOptionsHelp() + splitOptionHelp() +
        R"(  --json FILE         {"fragments": [{index, triangles, area_mm2, volume_mm3,
                      centre, box {min, max}}]}; '-' for standard output

exit codes: 0 ok, 2 usage, 3 unreadable surface or unwritable output,
            4 the split failed (the message says why)
)";
    return usage;
}

namespace {

constexpr std::string_view kName = "fragments";

} // namespace

int runFragments(std::span<const std::string> words, CliStreams& io)
{
    const auto arguments = Arguments::parse(words, withSurfaceOptions({{"json", true}, kSplitOption}));
    if (!arguments) {
        return usageError(io, kName, arguments.error());
    }
    const auto source = surfaceSourceFrom(*arguments);
    if (!source) {
        return usageError(io, kName, source.error());
    }
    const auto splitLine = splitLineOption(*arguments);
    if (!splitLine) {
        return usageError(io, kName, splitLine.error());
    }
    const SplitBone split = loadSplitBone(*source, *splitLine, io.err, io.progress);
    if (!split.bone) {
        return commandError(io, kName, split.exitCode, split.problem);
    }
    const std::vector<Fragment> fragments = findFragments(split.bone->mesh());
    nlohmann::json list = nlohmann::json::array();
    std::ostringstream table;
    table << std::fixed << std::setprecision(1) << fragments.size()
          << (fragments.size() == 1 ? " fragment" : " fragments") << " in " << source->path.string() << ":\n";
    for (std::size_t i = 0; i < fragments.size(); ++i) {
        const Fragment& fragment = fragments[i];
        const glm::vec3 size = fragment.box.size();
        table << "  " << std::setw(4) << i + 1 << "  " << std::setw(8) << fragment.triangles.size()
              << " triangles  " << std::setw(10) << fragment.area << " mm2  " << std::setw(11)
              << fragment.volume << " mm3  " << size.x << " x " << size.y << " x " << size.z << " mm at ("
              << fragment.centre.x << ", " << fragment.centre.y << ", " << fragment.centre.z << ")\n";
        list.push_back(
            {{"index", i + 1},
             {"triangles", fragment.triangles.size()},
             {"area_mm2", fragment.area},
             {"volume_mm3", fragment.volume},
             {"centre", pointJson(fragment.centre)},
             {"box", {{"min", pointJson(fragment.box.min)}, {"max", pointJson(fragment.box.max)}}}});
    }
    if (const std::string* json = arguments->value("json")) {
        if (Status written = writeJsonOutput(*json, {{"fragments", list}}, io); !written) {
            return commandError(io, kName, ExitBadInput, written.error());
        }
        if (*json == "-") {
            return ExitOk;
        }
    }
    io.out << table.str();
    return ExitOk;
}

} // namespace platefit
