// The plate catalog: the built-in plates.json and ring elements embedded in the
// program, or a user's plates.json used with the built-in rings.
#include "planning/catalog/catalog.h"

#include <numeric>

#include "core/file_io.h"
#include "core/limits.h"
#include "planning/catalog/catalog_rings.h"
#include "planning/catalog/detail/catalog_embedded.h"
#include "planning/catalog/detail/catalog_io.h"

namespace platefit {

float PlateSpec::overallLength() const
{
    return std::accumulate(pitches.begin(), pitches.end(), 0.0f) + ringOuterDiameter;
}

float PlateSpec::middleOffset() const
{
    const std::vector<float> offsets = holeOffsets();
    // The first bridge that ends past the centre holds it (or starts at it, when a
    // hole sits at the centre).
    std::size_t k = 0;
    while (k + 2 < offsets.size() && !(offsets[k + 1] > 1e-4f)) {
        ++k;
    }
    return 0.5f * (offsets[k] + offsets[k + 1]);
}

std::vector<float> PlateSpec::holeOffsets() const
{
    std::vector<float> offsets{0.0f};
    for (float pitch : pitches) {
        offsets.push_back(offsets.back() + pitch);
    }
    const float middle = 0.5f * offsets.back();
    for (float& offset : offsets) {
        offset -= middle;
    }
    return offsets;
}

namespace {

Expected<RingElement> builtinRing(const char* name)
{
    return parseRingObj(embedded::rings(name), std::string("built-in ") + name);
}

Expected<RingSet> builtinRings()
{
    Expected<RingElement> end = builtinRing("ring_end.obj");
    Expected<RingElement> middle = builtinRing("ring_middle.obj");
    Expected<RingElement> angle = builtinRing("ring_angle.obj");
    for (const Expected<RingElement>* ring : {&end, &middle, &angle}) {
        if (!*ring) {
            return fail(ring->error());
        }
    }
    return RingSet{std::move(*end), std::move(*middle), std::move(*angle)};
}

struct Contents {
    ParsedCatalog parsed;
    RingSet rings;
};

Expected<Contents> readCatalog(std::string_view json, const std::string& source)
{
    Expected<ParsedCatalog> parsed = parseCatalog(json, source);
    if (!parsed) {
        return fail(parsed.error());
    }
    Expected<RingSet> rings = builtinRings();
    if (!rings) {
        return fail(rings.error());
    }
    for (const PlateSpec& plate : parsed->plates) {
        if (Status fits = checkRingsFit(plate, *rings); !fits) {
            return fail("plate catalog '" + source + "': " + fits.error());
        }
    }
    return Contents{std::move(*parsed), std::move(*rings)};
}

} // namespace

Catalog::Catalog(std::vector<PlateSpec> plates, CatalogSettings settings, RingSet rings)
    : m_plates(std::move(plates)), m_settings(settings), m_rings(std::move(rings))
{
}

Expected<Catalog> Catalog::builtin()
{
    Expected<Contents> contents = readCatalog(embedded::rings("plates.json"), "built-in plates.json");
    if (!contents) {
        return fail(contents.error());
    }
    return Catalog(std::move(contents->parsed.plates), contents->parsed.settings, std::move(contents->rings));
}

Expected<Catalog> Catalog::fromFile(const std::filesystem::path& path)
{
    // Through the guarded reader: a device or a FIFO is refused, a file past the JSON limit unread.
    const Expected<std::string> text = readWholeFile(path, limits::kMaxJsonBytes);
    if (!text) {
        return fail("plate catalog: " + text.error());
    }
    Expected<Contents> contents = readCatalog(*text, path.string());
    if (!contents) {
        return fail(contents.error());
    }
    return Catalog(std::move(contents->parsed.plates), contents->parsed.settings, std::move(contents->rings));
}

const PlateSpec* Catalog::find(const std::string& article) const
{
    for (const PlateSpec& plate : m_plates) {
        if (plate.article == article) {
            return &plate;
        }
    }
    return nullptr;
}

} // namespace platefit
