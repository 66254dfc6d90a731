// Parsing the viewer's command line; every mistake gets a message naming the option.
#include "app/window/viewer_options.h"

#include "core/file_formats.h"
#include "planning/bone/bone.h"

#include <charconv>
#include <cmath>
#include <utility>

namespace platefit {
namespace {

std::optional<float> parseFloat(const std::string& text)
{
    float value = 0.0f;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

std::optional<int> parseInt(const std::string& text)
{
    int value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end) {
        return std::nullopt;
    }
    return value;
}

std::optional<glm::vec3> parsePoint(const std::string& text)
{
    glm::vec3 p{0.0f};
    std::size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        std::size_t comma = text.find(',', start);
        bool last = i == 2;
        if (last != (comma == std::string::npos)) {
            return std::nullopt;
        }
        auto value = parseFloat(text.substr(start, last ? std::string::npos : comma - start));
        if (!value) {
            return std::nullopt;
        }
        p[i] = *value;
        start = comma + 1;
    }
    return p;
}

std::optional<glm::ivec2> parseSize(const std::string& text)
{
    std::size_t x = text.find('x');
    if (x == std::string::npos) {
        return std::nullopt;
    }
    auto w = parseInt(text.substr(0, x));
    auto h = parseInt(text.substr(x + 1));
    if (!w || !h || *w < 64 || *h < 64 || *w > 8192 || *h > 8192) {
        return std::nullopt;
    }
    return glm::ivec2{*w, *h};
}

} // namespace

bool isPlanFile(const std::filesystem::path& path)
{
    const FileFormat* format = formatOfName(path);
    return format != nullptr && format->kind == FileKind::Plan;
}

std::optional<StartView> parseStartView(const std::string& name)
{
    static constexpr std::pair<const char*, StartView> names[] = {
        {"all", StartView::All},           {"coronal", StartView::Anterior},
        {"anterior", StartView::Anterior}, {"posterior", StartView::Posterior},
        {"sagittal", StartView::Left},     {"right", StartView::Right},
        {"left", StartView::Left},         {"axial", StartView::Superior},
        {"superior", StartView::Superior}, {"inferior", StartView::Inferior},
    };
    for (const auto& [text, view] : names) {
        if (name == text) {
            return view;
        }
    }
    return std::nullopt;
}

const char* viewerUsage()
{
    return "usage: platefit [MESH | PLAN.json] [--plan PLAN.json] [--plate ID]\n"
           "                [--center X,Y,Z [--angle DEG]] [--view NAME] [--size WxH]\n"
           "                [--iso VALUE|bone|dense-bone] [--ras] [--samples N]\n"
           "                [--frames N [--spin DEG] [--screenshot OUT.png]]\n"
           "       platefit viewer ...          (the same)\n"
           "       platefit <subcommand> ...   (headless; see platefit help)\n"
           "  MESH      bone surface (.stl, .obj) or CT volume (NRRD, NIfTI, MetaImage, INR, DICOM folder)\n"
           "  --ras     the surface file is in RAS (+x right, +y anterior): mirrored in x and y\n"
           "            into platefit's LPS (+x the patient's left, +y posterior, +z superior)\n"
           "  --view    all, coronal|anterior, posterior, sagittal|left, right,\n"
           "            axial|superior, inferior\n"
           "  --samples multisampling (default 4; 0 renders faster in software)\n"
           "  --frames  render N frames and exit, printing frame times (benchmark, screenshots)\n"
           "  --spin    turn the view by DEG each frame, so every frame is drawn anew\n";
}

Expected<ViewerOptions> parseViewerOptions(const std::vector<std::string>& args)
{
    ViewerOptions options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg == "-h" || arg == "--help") {
            options.help = true;
            continue;
        }
        if (arg == "--ras") {
            options.space = SurfaceSpace::Ras;
            continue;
        }
        if (!arg.starts_with("--")) {
            std::filesystem::path path(arg);
            auto& slot = isPlanFile(path) ? options.plan : options.mesh;
            if (slot) {
                return fail("more than one " + std::string(isPlanFile(path) ? "plan" : "mesh") + " given: '" +
                            slot->string() + "' and '" + arg + "'");
            }
            slot = path;
            continue;
        }
        if (i + 1 >= args.size()) {
            return fail("option " + arg + " needs a value");
        }
        const std::string& value = args[++i];
        auto bad = [&](const char* expected) {
            return fail("option " + arg + ": '" + value + "' is not " + expected);
        };
        if (arg == "--plan") {
            if (options.plan) {
                return fail("more than one plan given: '" + options.plan->string() + "' and '" + value + "'");
            }
            options.plan = value;
        } else if (arg == "--plate") {
            options.plate = value;
        } else if (arg == "--center") {
            options.centre = parsePoint(value);
            if (!options.centre) {
                return bad("a point X,Y,Z in mm");
            }
        } else if (arg == "--angle") {
            options.angle = parseFloat(value);
            if (!options.angle) {
                return bad("an angle in degrees");
            }
        } else if (arg == "--view") {
            auto view = parseStartView(value);
            if (!view) {
                return bad("a view (coronal, sagittal, axial, posterior, left, inferior, all)");
            }
            options.view = *view;
        } else if (arg == "--size") {
            auto size = parseSize(value);
            if (!size) {
                return bad("a size WxH between 64 and 8192");
            }
            options.size = *size;
        } else if (arg == "--iso") {
            auto iso = parseThreshold(value);
            if (!iso) {
                return fail("--iso: " + iso.error());
            }
            options.iso = *iso;
        } else if (arg == "--samples") {
            auto samples = parseInt(value);
            if (!samples || *samples < 0 || *samples > 16) {
                return bad("a number of samples from 0 to 16");
            }
            options.samples = *samples;
        } else if (arg == "--frames") {
            auto frames = parseInt(value);
            if (!frames || *frames < 1) {
                return bad("a positive number of frames");
            }
            options.frames = *frames;
        } else if (arg == "--spin") {
            auto spin = parseFloat(value);
            if (!spin) {
                return bad("an angle in degrees per frame");
            }
            options.spin = *spin;
        } else if (arg == "--screenshot") {
            options.screenshot = value;
        } else {
            return fail("unknown option " + arg);
        }
    }
    if (options.angle && !options.centre) {
        return fail("--angle needs --center");
    }
    if (options.screenshot && options.frames == 0) {
        return fail("--screenshot needs --frames N");
    }
    if (options.spin != 0.0f && options.frames == 0) {
        return fail("--spin needs --frames N");
    }
    return options;
}

} // namespace platefit
