// Building the plates of a plan on every hardware thread and handing them on
// in plan order while the later ones are still being built (see
// buildPlatesInOrder in export_plates.h).
#include <condition_variable>
#include <functional>
#include <mutex>

#include "core/parallel_shares.h"
#include "planning/pipeline/export_plates.h"
#include "planning/pipeline/plate_pipeline.h"

namespace platefit {

namespace {

// The plates between the builders and take: which are claimed, which are
// ready, how many are taken. A builder waits before a plate more than
// `window` plates ahead of take; take builds a plate itself that no builder
// has claimed yet (there may be none: a thread that could not be started).
class PlateQueue {
public:
    using Build = std::function<std::shared_ptr<const PlateGeometry>(std::size_t)>;

    PlateQueue(std::size_t plates, std::size_t window, Build build)
        : m_ready(plates), m_window(window), m_build(std::move(build))
    {
    }

    // A builder's turn: claims the next plate once it is inside the window and
    // builds it; false when every plate is claimed or the queue is stopped.
    bool buildNext()
    {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock,
                       [&] { return m_stopped || m_next >= m_ready.size() || m_next < m_taken + m_window; });
        if (m_stopped || m_next >= m_ready.size()) {
            return false;
        }
        const std::size_t index = m_next++;
        lock.unlock();
        put(index, m_build(index));
        return true;
    }

    // Plate index (the one after the last taken) once it is ready, built here
    // when no builder has claimed it; null when the queue is stopped first.
    std::shared_ptr<const PlateGeometry> take(std::size_t index)
    {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_stopped || m_ready[index] != nullptr || m_next <= index; });
        if (m_stopped) {
            return nullptr;
        }
        if (!m_ready[index]) {
            m_next = index + 1; // every plate before it is claimed, and taken
            lock.unlock();
            put(index, m_build(index));
            lock.lock();
        }
        std::shared_ptr<const PlateGeometry> geometry = std::move(m_ready[index]);
        m_taken = index + 1;
        lock.unlock();
        m_changed.notify_all();
        return geometry;
    }

    // Every wait ends, and no more plates are claimed.
    void stop()
    {
        {
            const std::lock_guard lock(m_mutex);
            m_stopped = true;
        }
        m_changed.notify_all();
    }

private:
    void put(std::size_t index, std::shared_ptr<const PlateGeometry> geometry)
    {
        {
            const std::lock_guard lock(m_mutex);
            m_ready[index] = std::move(geometry);
        }
        m_changed.notify_all();
    }

    std::vector<std::shared_ptr<const PlateGeometry>> m_ready;
    const std::size_t m_window;
    const Build m_build;
    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::size_t m_next = 0; // the next plate to claim
    std::size_t m_taken = 0;
    bool m_stopped = false;
};

} // namespace

Status buildPlatesInOrder(const Surface& bone, const Catalog& catalog, const std::vector<ExportPlate>& plates,
                          const std::vector<FractureLine>& fractures, PlateParts parts,
                          const std::function<Status(BuiltPlate&&)>& take,
                          std::span<const std::uint32_t> fragmentOf, Progress* progress)
{
    const PlateRequest request{.buildShell = true,
                               .fractures = &fractures,
                               .measureFit = parts == PlateParts::ShellAndFit,
                               .fragmentOf = fragmentOf};
    std::size_t toBuild = 0;
    for (const ExportPlate& plate : plates) {
        toBuild += plate.built ? 0 : 1;
    }
    // The plates are independent (the bone is read-only and thread-safe).
    constexpr std::size_t kMinPlatesPerBuilder = 4;
    constexpr std::size_t kPlatesAheadPerBuilder = 8;
    const std::size_t builders = sharesFor(toBuild, kMinPlatesPerBuilder);
    PlateQueue queue(plates.size(), kPlatesAheadPerBuilder * builders, [&](std::size_t index) {
        const ExportPlate& plate = plates[index];
        return plate.built ? plate.built
                           : std::make_shared<const PlateGeometry>(
                                 computePlate(bone, catalog, plate.planned, request));
    });
    Status taken = Done{};
    // take runs on this thread, beside the builders.
    const auto stoppingOnFailure = [&queue](const auto& work) {
        try {
            work();
        } catch (...) {
            queue.stop();
            throw;
        }
    };
    runBeside(
        builders,
        [&](std::size_t) {
            stoppingOnFailure([&] {
                while (queue.buildNext()) {
                }
            });
        },
        [&] {
            stoppingOnFailure([&] {
                for (std::size_t index = 0; index < plates.size(); ++index) {
                    reportProgress(progress, "plates", double(index) / double(plates.size()));
                    std::shared_ptr<const PlateGeometry> geometry = queue.take(index);
                    if (!geometry) {
                        return; // a builder failed: runBeside throws what it threw
                    }
                    if (Status status = take({index + 1, plates[index].planned, std::move(geometry)});
                        !status) {
                        taken = std::move(status);
                        queue.stop();
                        return;
                    }
                }
            });
        });
    reportProgress(progress, "plates", 1.0); // all taken, or stopped by take's failure
    return taken;
}

std::vector<BuiltPlate> buildPlates(const Surface& bone, const Catalog& catalog,
                                    const std::vector<ExportPlate>& plates,
                                    const std::vector<FractureLine>& fractures, PlateParts parts,
                                    std::span<const std::uint32_t> fragmentOf, Progress* progress)
{
    std::vector<BuiltPlate> built;
    built.reserve(plates.size());
    // Keeping a plate cannot fail.
    (void)buildPlatesInOrder(
        bone, catalog, plates, fractures, parts,
        [&](BuiltPlate&& plate) {
            built.push_back(std::move(plate));
            return Status(Done{});
        },
        fragmentOf, progress);
    return built;
}

} // namespace platefit
