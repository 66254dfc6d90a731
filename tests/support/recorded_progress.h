// A Progress that records every report, in order, for tests of the work that
// reports; it cancels once it has been told cancelAfter times (0: never).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/progress.h"

namespace platefit::test {

class RecordedProgress final : public Progress {
public:
    explicit RecordedProgress(int cancelAfter = 0) : m_cancelAfter(cancelAfter) {}

    void report(std::string_view stage, double fraction) override
    {
        stages.emplace_back(stage);
        fractions.push_back(fraction);
    }
    bool cancelled() const override
    {
        return m_cancelAfter > 0 && static_cast<int>(fractions.size()) >= m_cancelAfter;
    }

    std::vector<std::string> stages;
    std::vector<double> fractions;

private:
    int m_cancelAfter;
};

} // namespace platefit::test
