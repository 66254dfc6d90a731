// Building the plates of a plan on every hardware thread and handing them on
// in plan order while the later ones are still being built (see
// buildPlatesInOrder in export_plates.h).
#include <atomic>
#include <condition_variable>
#include <mutex>

#include "geometry/parallel_shares.h"
#include "planning/export_plates.h"
#include "planning/plate_pipeline.h"

namespace platefit {

namespace {

// The plates between the builders and take: which are ready, how many are taken.
// A builder waits before a plate more than `window` plates ahead of take.
class PlateQueue {
public:
    PlateQueue(std::size_t plates, std::size_t window) : m_ready(plates), m_window(window) {}

    // The builder's next plate, once it is inside the window; none when every
    // plate is claimed or the queue is stopped.
    std::optional<std::size_t> claim()
    {
        const std::size_t index = m_next.fetch_add(1);
        if (index >= m_ready.size()) {
            return std::nullopt;
        }
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_stopped || index < m_taken + m_window; });
        return m_stopped ? std::nullopt : std::optional(index);
    }

    void put(std::size_t index, std::shared_ptr<const PlateGeometry> geometry)
    {
        {
            const std::lock_guard lock(m_mutex);
            m_ready[index] = std::move(geometry);
        }
        m_changed.notify_all();
    }

    // Plate index (the one after the last taken) once it is ready; null when
    // the queue is stopped first.
    std::shared_ptr<const PlateGeometry> take(std::size_t index)
    {
        std::shared_ptr<const PlateGeometry> geometry;
        {
            std::unique_lock lock(m_mutex);
            m_changed.wait(lock, [&] { return m_stopped || m_ready[index] != nullptr; });
            if (m_stopped) {
                return nullptr;
            }
            geometry = std::move(m_ready[index]);
            m_taken = index + 1;
        }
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
    std::vector<std::shared_ptr<const PlateGeometry>> m_ready;
    const std::size_t m_window;
    std::atomic<std::size_t> m_next{0};
    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::size_t m_taken = 0;
    bool m_stopped = false;
};

} // namespace

Status buildPlatesInOrder(const Surface& bone, const Catalog& catalog, const std::vector<ExportPlate>& plates,
                          const std::vector<FractureLine>& fractures, PlateParts parts,
                          const std::function<Status(BuiltPlate&&)>& take)
{
    const PlateRequest request{
        .buildShell = true, .fractures = &fractures, .measureFit = parts == PlateParts::ShellAndFit};
    std::size_t toBuild = 0;
    for (const ExportPlate& plate : plates) {
        toBuild += plate.built ? 0 : 1;
    }
    // The plates are independent (the bone is read-only and thread-safe).
    constexpr std::size_t kMinPlatesPerBuilder = 4;
    constexpr std::size_t kPlatesAheadPerBuilder = 8;
    const std::size_t builders = sharesFor(toBuild, kMinPlatesPerBuilder);
    PlateQueue queue(plates.size(), kPlatesAheadPerBuilder * builders);
    Status taken = Done{};
    // The builders, and take on this thread (runShares runs the last share here).
    runShares(builders + 1, [&](std::size_t share) {
        try {
            if (share < builders) {
                while (const std::optional<std::size_t> index = queue.claim()) {
                    const ExportPlate& plate = plates[*index];
                    queue.put(*index, plate.built ? plate.built
                                                  : std::make_shared<const PlateGeometry>(
                                                        computePlate(bone, catalog, plate.planned, request)));
                }
                return;
            }
            for (std::size_t index = 0; index < plates.size(); ++index) {
                std::shared_ptr<const PlateGeometry> geometry = queue.take(index);
                if (!geometry) {
                    return; // a builder failed: runShares throws what it threw
                }
                if (Status status = take({index + 1, plates[index].planned, std::move(geometry)}); !status) {
                    taken = std::move(status);
                    queue.stop();
                    return;
                }
            }
        } catch (...) {
            queue.stop();
            throw;
        }
    });
    return taken;
}

std::vector<BuiltPlate> buildPlates(const Surface& bone, const Catalog& catalog,
                                    const std::vector<ExportPlate>& plates,
                                    const std::vector<FractureLine>& fractures, PlateParts parts)
{
    std::vector<BuiltPlate> built;
    built.reserve(plates.size());
    // Keeping a plate cannot fail.
    (void)buildPlatesInOrder(bone, catalog, plates, fractures, parts, [&](BuiltPlate&& plate) {
        built.push_back(std::move(plate));
        return Status(Done{});
    });
    return built;
}

} // namespace platefit
