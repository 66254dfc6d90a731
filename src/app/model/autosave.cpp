// Autosave places, the restore rule and the timed write (see autosave.h).
#include "app/model/autosave.h"

#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <system_error>

namespace platefit {

namespace {

const char* const suffix = ".autosave.json";

std::optional<std::filesystem::file_time_type> modified(const std::filesystem::path& path)
{
    std::error_code ec;
    if (path.empty() || !std::filesystem::is_regular_file(path, ec)) {
        return std::nullopt;
    }
    auto time = std::filesystem::last_write_time(path, ec);
    return ec ? std::nullopt : std::optional(time);
}

} // namespace

AutosavePlaces autosavePlaces(const std::filesystem::path& plan, const std::filesystem::path& stateFolder)
{
    AutosavePlaces places;
    places.beside = plan.parent_path() / (plan.stem().string() + suffix);
    if (!stateFolder.empty()) {
        // The state folder holds the autosaves of every folder that cannot be
        // written: the name carries a hash of the plan's whole path.
        std::error_code ec;
        const std::string whole = std::filesystem::absolute(places.beside, ec).lexically_normal().string();
        char hash[17];
        std::snprintf(hash, sizeof hash, "%016zx", std::hash<std::string>{}(whole));
        places.fallback = stateFolder / (plan.stem().string() + "-" + hash + suffix);
    }
    return places;
}

std::filesystem::path defaultPlanPath(const std::filesystem::path& bone)
{
    return bone.parent_path() / (bone.stem().string() + "_plan.json");
}

std::filesystem::path stateFolder(const char* xdgStateHome, const char* home)
{
    auto absolute = [](const char* value) {
        return value != nullptr && std::filesystem::path(value).is_absolute() ? std::filesystem::path(value)
                                                                              : std::filesystem::path();
    };
    if (auto xdg = absolute(xdgStateHome); !xdg.empty()) {
        return xdg / "platefit";
    }
    if (auto user = absolute(home); !user.empty()) {
        return user / ".local" / "state" / "platefit";
    }
    return {};
}

std::optional<std::filesystem::path> autosaveToRestore(const AutosavePlaces& places,
                                                       const std::filesystem::path& plan)
{
    auto beside = modified(places.beside);
    auto fallback = modified(places.fallback);
    if (!beside && !fallback) {
        return std::nullopt;
    }
    const bool useBeside = beside && (!fallback || *beside >= *fallback);
    const auto newest = useBeside ? *beside : *fallback;
    if (auto saved = modified(plan); saved && *saved >= newest) {
        return std::nullopt; // saved since: the plan holds the work
    }
    return useBeside ? places.beside : places.fallback;
}

void Autosave::changed(Clock::time_point now)
{
    if (!m_due) {
        m_due = now + delay;
    }
}

// savePlan, whatever goes wrong: the autosave runs unasked, so it must never
// take the plan down with it (a file name JSON cannot hold, memory running out).
Status Autosave::writeTo(const Plan& plan, const std::filesystem::path& path)
{
    try {
        return savePlan(plan, path);
    } catch (const std::exception& error) {
        return fail("cannot write " + path.string() + ": " + error.what());
    }
}

Expected<std::filesystem::path> Autosave::write(const Plan& plan)
{
    m_due.reset();
    Status beside = writeTo(plan, m_places.beside);
    if (beside) {
        return m_places.beside;
    }
    if (m_places.fallback.empty()) {
        return fail("cannot autosave the plan: " + beside.error() + ", and there is no state folder");
    }
    std::error_code ec;
    std::filesystem::create_directories(m_places.fallback.parent_path(), ec);
    if (Status inState = writeTo(plan, m_places.fallback); !inState) {
        return fail("cannot autosave the plan: " + beside.error() + "; " + inState.error());
    }
    return m_places.fallback;
}

void Autosave::remove()
{
    m_due.reset();
    std::error_code ec;
    for (const std::filesystem::path& place : {m_places.beside, m_places.fallback}) {
        if (!place.empty()) {
            std::filesystem::remove(place, ec); // gone or never written: either way none is left
        }
    }
}

} // namespace platefit
