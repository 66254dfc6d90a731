// The current plate's model and its compression bend: edits that change what
// is built, not where it lies, so the centre and the aim stay as they are.
#include <algorithm>
#include <cmath>

#include "app/model/app_state.h"
#include "core/limits.h"

namespace platefit {

const PlateSpec* AppState::currentSpec() const { return m_catalog->find(m_current.planned.id); }

void AppState::setArticle(const std::string& article)
{
    if (m_catalog->find(article) == nullptr || article == m_current.planned.id) {
        return;
    }
    m_current.planned.id = article;
    m_current.planned.armMarkers.clear();
    edited(m_current);
}

Status AppState::mirrorPlate()
{
    const PlateSpec* spec = currentSpec();
    if (spec == nullptr) {
        return fail("no plate to mirror: the catalog has none");
    }
    const PlateSpec* mirror = m_catalog->mirrorOf(*spec);
    if (mirror == nullptr) {
        return fail(spec->id + " has no mirror image in the catalog");
    }
    // By id: the article may be missing, and two plates could share one.
    setArticle(mirror->id);
    return Done{};
}

void AppState::setOffset(float mm)
{
    if (!std::isfinite(mm)) {
        return;
    }
    const auto& range = limits::kCompressionOffsetMm;
    mm = std::clamp(mm, static_cast<float>(range.min), static_cast<float>(range.max));
    if (mm == m_current.planned.offsetMm) {
        return; // no edit: an undo step is made only of a change
    }
    m_current.planned.offsetMm = mm;
    edited(m_current);
}

} // namespace platefit
