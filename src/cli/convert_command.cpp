// `platefit convert`: a CT volume turned into its bone surface and written as STL,
// the job that used to need a separate program.
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "cli/arguments.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/detail/input_surface.h"
#include "core/file_formats.h"
#include "core/stopwatch.h"
#include "mesh/mesh_topology.h"

namespace platefit {

std::string_view convertUsage()
{
    static const std::string usage =
        R"(usage: platefit convert VOLUME --iso VALUE|bone|dense-bone -o SURFACE.stl
                        [--step K] [--all-pieces] [--scale S] [--ascii] [--check]

Reads a CT volume and writes the isosurface at the threshold as STL, in mm in
LPS (+x the patient's left, +y posterior, +z superior), so it lines up with other
surfaces of the same scan.

  VOLUME            )" +
        endingsOf(FileKind::Volume) + R"(, or a
                    folder holding one DICOM series
  --iso VALUE       voxels at or above VALUE are bone; 'bone' is 300 HU and
                    'dense-bone' 700 HU (for CT in Hounsfield units)
  -o, --out FILE    the STL to write
  --step K          use every K-th voxel along each axis (quick previews; 1 to 8,
                    default 1)
  --all-pieces      keep every piece of the surface (default: only the largest,
                    which drops speckle and loose fragments)
  --scale S         multiply positions by S (0.001 to 1000)
  --ascii           write ASCII STL instead of binary
  --check           also count the surface's pieces and say whether it is closed
                    (a pass over every edge: seconds on a whole-head CT)

exit codes: 0 ok, 2 usage, 3 unreadable volume or unwritable output
)";
    return usage;
}

namespace {

constexpr std::string_view kName = "convert";

} // namespace

int runConvert(std::span<const std::string> words, CliStreams& io)
{
    if (words.empty() || words[0].rfind("-", 0) == 0) {
        return usageError(io, kName,
                          "the volume comes first: platefit convert VOLUME --iso VALUE -o OUT.stl");
    }
    std::vector<std::string> rest(words.begin() + 1, words.end());
    for (std::string& word : rest) {
        word = word == "-o" ? "--out" : word;
    }
    const std::vector<OptionSpec> options{{"iso", true},         {"out", true},   {"step", true},
                                          {"all-pieces", false}, {"scale", true}, {"ascii", false},
                                          {"check", false}};
    const auto arguments = Arguments::parse(rest, options);
    if (!arguments) {
        return usageError(io, kName, arguments.error());
    }
    const auto iso = isoOption(*arguments);
    const auto out = arguments->required("out");
    const auto step = arguments->integer("step", 1, limits::kVoxelStep);
    const auto scale = arguments->number("scale", 1.0f, limits::kScale);
    if (!iso) {
        return usageError(io, kName, iso.error());
    }
    if (!out) {
        return usageError(io, kName, out.error());
    }
    if (!step) {
        return usageError(io, kName, step.error());
    }
    if (!scale) {
        return usageError(io, kName, scale.error());
    }
    const std::filesystem::path volume = words[0];
    if (!isVolumePath(volume)) {
        return usageError(io, kName,
                          "'" + volume.string() + "' is not a volume (see --help for the formats)");
    }
    const Stopwatch clock;
    const auto loaded =
        loadBoneMesh({volume, *scale, *iso, *step, arguments->flag("all-pieces")}, io.progress);
    if (!loaded) {
        return commandError(io, kName, ExitBadInput, loaded.error());
    }
    const double surfaceMs = clock.elapsedMs();
    printLoadWarnings(loaded->report, io.err);
    const Status written =
        writeStl(*out, loaded->mesh, arguments->flag("ascii") ? StlFormat::Ascii : StlFormat::Binary);
    if (!written) {
        return commandError(io, kName, ExitBadInput, written.error());
    }
    const glm::vec3 size = boundingBox(loaded->mesh).size();
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "wrote " << *out << ": " << loaded->mesh.triangles.size()
         << " triangles";
    if (arguments->flag("check")) {
        const ShellCheck shell = checkShell(loaded->mesh);
        line << ", " << shell.components << (shell.components == 1 ? " piece" : " pieces")
             << (shell.closedManifold() ? ", closed" : ", NOT closed") << ", volume " << std::setprecision(0)
             << shell.volume << " mm3" << std::setprecision(1);
    }
    line << ", " << size.x << " x " << size.y << " x " << size.z << " mm (read + surface "
         << std::setprecision(0) << surfaceMs << " ms)\n";
    io.out << line.str();
    return ExitOk;
}

} // namespace platefit
