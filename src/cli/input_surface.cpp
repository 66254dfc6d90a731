// Parsing the surface options and printing what loading noted (see input_surface.h).
#include "cli/detail/input_surface.h"

#include <cmath>

#include "core/number_text.h"

namespace platefit {

std::vector<OptionSpec> withSurfaceOptions(std::vector<OptionSpec> options)
{
    options.push_back({"mesh", true});
    options.push_back({"scale", true});
    options.push_back({"iso", true});
    options.push_back({"step", true});
    options.push_back({"all-pieces", false});
    options.push_back({"ras", false});
    return options;
}

std::string surfaceOptionsHelp()
{
    return R"(  --mesh FILE         the bone surface, or a CT volume (with --iso)
  --scale S           multiply the surface's coordinates by S (e.g. 1000 for metres;
                      0.001 to 1000)
  --ras               the surface file is in RAS (+x right, +y anterior): mirrored in
                      x and y into platefit's LPS (+x the patient's left, +y posterior)
  --iso VALUE         a CT volume's bone threshold: a number, bone (300 HU) or dense-bone
  --step K            a CT volume's voxel step (1 to 8, default 1)
  --all-pieces        a CT volume's surface keeps every piece (default: only the
                      largest, which drops speckle and loose fragments)
)";
}

Expected<float> isoOption(const Arguments& arguments)
{
    const auto text = arguments.required("iso");
    if (!text) {
        return Error{text.error()};
    }
    auto iso = parseThreshold(*text);
    if (!iso) {
        return fail("--iso: " + iso.error());
    }
    if (Status checked = limits::checkRange("--iso", *iso, limits::kThreshold); !checked) {
        return Error{checked.error()};
    }
    return iso;
}

Expected<SurfaceSource> surfaceSourceFrom(const Arguments& arguments)
{
    auto path = arguments.required("mesh");
    if (!path) {
        return Error{path.error()};
    }
    auto scale = arguments.number("scale", 1.0f, limits::kScale);
    if (!scale) {
        return Error{scale.error()};
    }
    auto step = arguments.integer("step", 1, limits::kVoxelStep);
    if (!step) {
        return Error{step.error()};
    }
    SurfaceSource source{*path,
                         *scale,
                         std::nullopt,
                         *step,
                         arguments.flag("all-pieces"),
                         arguments.flag("ras") ? SurfaceSpace::Ras : SurfaceSpace::Lps};
    if (arguments.value("iso") != nullptr) {
        auto iso = isoOption(arguments);
        if (!iso) {
            return Error{iso.error()};
        }
        source.iso = *iso;
    }
    if (isVolumePath(source.path)) {
        if (!source.iso) {
            return fail("'" + source.path.string() +
                        "' is a CT volume: pass --iso VALUE (or --iso bone for 300 HU) to choose the bone "
                        "threshold");
        }
    }
    return source;
}

void printLoadWarnings(const LoadReport& report, std::ostream& out)
{
    for (const std::string& note : report.notes) {
        out << "note: " << note << '\n';
    }
    for (const std::string& warning : report.warnings) {
        out << "warning: " << warning << '\n';
    }
    if (report.likelyScale) {
        out << "hint: load it with --scale " << numberText(*report.likelyScale) << " to convert it to mm\n";
    } else if (report.implausibleSize) {
        out << "hint: load it with --scale to convert it to mm\n";
    }
    if (report.piecesDropped > 0) {
        out << "hint: use --all-pieces to keep every piece\n";
    }
}

} // namespace platefit
