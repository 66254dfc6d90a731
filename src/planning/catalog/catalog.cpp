// The plate catalog: the built-in plates.json and ring elements embedded in the
// program, or a user's plates.json used with the built-in rings.
#include "planning/catalog/catalog.h"

#include <algorithm>
#include <numeric>

#include "core/file_io.h"
#include "core/limits.h"
#include "planning/catalog/catalog_rings.h"
#include "planning/catalog/detail/catalog_embedded.h"
#include "planning/catalog/detail/catalog_io.h"

namespace platefit {

glm::vec2 PlateLayout::vertex(int index) const
{
    return isNode(index) ? nodes[std::size_t(index) - holes.size()] : holes[std::size_t(index)];
}

PlateLayout straightLayout(const std::vector<float>& pitches)
{
    PlateLayout layout;
    float along = 0.0f;
    layout.holes.push_back({0.0f, 0.0f});
    for (const float pitch : pitches) {
        along += pitch;
        layout.holes.push_back({along, 0.0f});
        layout.bars.push_back({int(layout.holes.size()) - 2, int(layout.holes.size()) - 1});
    }
    for (glm::vec2& hole : layout.holes) {
        hole.x -= 0.5f * along;
    }
    return layout;
}

PlateLayout mirroredLayout(const PlateLayout& layout)
{
    PlateLayout mirrored = layout;
    for (std::vector<glm::vec2>* points : {&mirrored.holes, &mirrored.nodes}) {
        for (glm::vec2& p : *points) {
            p.y = -p.y;
        }
    }
    return mirrored;
}

float PlateSpec::overallLength() const
{
    if (straight()) {
        return std::accumulate(pitches.begin(), pitches.end(), 0.0f) + ringOuterDiameter;
    }
    float widest = 0.0f;
    for (const glm::vec2& a : layout.holes) {
        for (const glm::vec2& b : layout.holes) {
            widest = std::max(widest, glm::distance(a, b));
        }
    }
    return widest + ringOuterDiameter;
}

float PlateSpec::middleOffset() const
{
    const std::vector<float> offsets = holeOffsets();
    if (offsets.size() < 2) {
        return 0.0f; // a shaped plate's middle is its root, at its centre
    }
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
    std::map<std::string, std::vector<RingElement>> layoutElements; // by plate id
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
    std::map<std::string, std::vector<RingElement>> layoutElements;
    for (const PlateSpec& plate : parsed->plates) {
        if (Status fits = checkRingsFit(plate, *rings); !fits) {
            return fail("plate catalog '" + source + "': " + fits.error());
        }
        // A shaped plate's elements are made from its own layout: a user's has no OBJ in rings/.
        if (!plate.straight()) {
            Expected<std::vector<RingElement>> elements = generateLayoutElements(plate);
            if (!elements) {
                return fail("plate catalog '" + source + "': " + elements.error());
            }
            layoutElements.emplace(plate.id, std::move(*elements));
        }
    }
    return Contents{std::move(*parsed), std::move(*rings), std::move(layoutElements)};
}

} // namespace

Catalog::Catalog(std::vector<PlateSpec> plates, CatalogSettings settings, RingSet rings,
                 std::map<std::string, std::vector<RingElement>> layoutElements)
    : m_plates(std::move(plates)), m_settings(settings), m_rings(std::move(rings)),
      m_layoutElements(std::move(layoutElements))
{
}

Expected<Catalog> Catalog::builtin()
{
    Expected<Contents> contents = readCatalog(embedded::rings("plates.json"), "built-in plates.json");
    if (!contents) {
        return fail(contents.error());
    }
    return Catalog(std::move(contents->parsed.plates), contents->parsed.settings, std::move(contents->rings),
                   std::move(contents->layoutElements));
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
    return Catalog(std::move(contents->parsed.plates), contents->parsed.settings, std::move(contents->rings),
                   std::move(contents->layoutElements));
}

const PlateSpec* Catalog::find(const std::string& name) const
{
    for (const PlateSpec& plate : m_plates) {
        if (plate.id == name || plate.article == name) {
            return &plate;
        }
    }
    return nullptr;
}

const PlateSpec* Catalog::mirrorOf(const PlateSpec& plate) const
{
    const PlateLayout mirrored = mirroredLayout(plate.layout);
    if (mirrored == plate.layout) {
        return nullptr;
    }
    for (const PlateSpec& other : m_plates) {
        if (other.layout == mirrored) {
            return &other;
        }
    }
    return nullptr;
}

const std::vector<RingElement>* Catalog::layoutElements(const PlateSpec& plate) const
{
    // By id, and only for this catalog's plate of that id (another catalog's may differ).
    const auto found = m_layoutElements.find(plate.id);
    const PlateSpec* own = find(plate.id);
    return found == m_layoutElements.end() || !own || !(own->layout == plate.layout) ? nullptr
                                                                                     : &found->second;
}

} // namespace platefit
