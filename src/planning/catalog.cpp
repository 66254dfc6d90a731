// The plate catalog: the built-in plates.json and ring elements embedded in the
// program, or a user's plates.json used with the built-in rings.
#include "planning/catalog.h"

#include <fstream>
#include <iterator>
#include <numeric>

#include "planning/catalog_embedded.h"
#include "planning/catalog_io.h"
#include "planning/catalog_rings.h"

namespace platefit {

float PlateSpec::overallLength() const
{
    return std::accumulate(pitches.begin(), pitches.end(), 0.0f) + ringOuterDiameter;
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
    std::vector<PlateSpec> plates;
    RingSet rings;
};

Expected<Contents> readCatalog(std::string_view json, const std::string& source)
{
    Expected<std::vector<PlateSpec>> plates = parsePlates(json, source);
    if (!plates) {
        return fail(plates.error());
    }
    Expected<RingSet> rings = builtinRings();
    if (!rings) {
        return fail(rings.error());
    }
    for (const PlateSpec& plate : *plates) {
        if (Status fits = checkRingsFit(plate, *rings); !fits) {
            return fail("plate catalog '" + source + "': " + fits.error());
        }
    }
    return Contents{std::move(*plates), std::move(*rings)};
}

} // namespace

Catalog::Catalog(std::vector<PlateSpec> plates, RingSet rings)
    : m_plates(std::move(plates)), m_rings(std::move(rings))
{
}

Expected<Catalog> Catalog::builtin()
{
    Expected<Contents> contents = readCatalog(embedded::rings("plates.json"), "built-in plates.json");
    if (!contents) {
        return fail(contents.error());
    }
    return Catalog(std::move(contents->plates), std::move(contents->rings));
}

Expected<Catalog> Catalog::fromFile(const std::filesystem::path& path)
{
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        return fail("cannot read plate catalog '" + path.string() + "': no such file or not readable");
    }
    const std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
    Expected<Contents> contents = readCatalog(text, path.string());
    if (!contents) {
        return fail(contents.error());
    }
    return Catalog(std::move(contents->plates), std::move(contents->rings));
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
