// Loading the bone surface for a subcommand (see input_surface.h).
#include "cli/input_surface.h"

#include "geometry/stopwatch.h"

namespace platefit {

std::vector<OptionSpec> withSurfaceOptions(std::vector<OptionSpec> options)
{
    options.push_back({"mesh", true});
    options.push_back({"scale", true});
    options.push_back({"iso", true});
    options.push_back({"step", true});
    options.push_back({"all-pieces", false});
    return options;
}

Expected<SurfaceSource> surfaceSourceFrom(const Arguments& arguments)
{
    auto path = arguments.required("mesh");
    if (!path) {
        return Error{path.error()};
    }
    auto scale = arguments.number("scale", 1.0f);
    if (!scale) {
        return Error{scale.error()};
    }
    if (!(*scale > 0.0f)) {
        return fail("--scale must be positive, got '" + *arguments.value("scale") + "'");
    }
    auto step = arguments.integer("step", 1);
    if (!step) {
        return Error{step.error()};
    }
    const std::string* iso = arguments.value("iso");
    return SurfaceSource{*path, *scale, iso ? *iso : "", *step, arguments.flag("all-pieces")};
}

Expected<SurfaceMesh> loadSurfaceMesh(const SurfaceSource& source, std::ostream& warnings)
{
    const Stopwatch clock;
    auto loaded = loadBoneSurface(source);
    if (!loaded) {
        return Error{loaded.error()};
    }
    SurfaceMesh result{std::move(*loaded), clock.elapsedMs()};
    for (const std::string& warning : result.loaded.report.warnings) {
        warnings << "warning: " << warning << '\n';
    }
    return result;
}

Expected<std::shared_ptr<const Surface>> buildSurface(TriMesh mesh)
{
    return Surface::build(std::make_shared<const TriMesh>(std::move(mesh)));
}

Expected<InputSurface> loadInputSurface(const SurfaceSource& source, std::ostream& warnings)
{
    auto mesh = loadSurfaceMesh(source, warnings);
    if (!mesh) {
        return Error{mesh.error()};
    }
    const Stopwatch clock;
    auto surface = buildSurface(std::move(mesh->loaded.mesh));
    if (!surface) {
        return Error{surface.error()};
    }
    return InputSurface{std::move(*surface), std::move(mesh->loaded.report), mesh->loadMs, clock.elapsedMs()};
}

} // namespace platefit
