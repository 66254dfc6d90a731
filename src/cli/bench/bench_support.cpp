// Medians, timing tables and temporary files for the benchmarks (see bench_support.h).
#include "cli/bench/detail/bench_support.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <system_error>

namespace platefit {

double median(std::vector<double> values)
{
    if (values.empty()) {
        return 0.0;
    }
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

void Timings::add(const std::string& row, double ms)
{
    if (!m_series.count(row)) {
        m_order.push_back(row);
    }
    m_series[row].push_back(ms);
}

double Timings::median(const std::string& row) const
{
    const auto it = m_series.find(row);
    return it == m_series.end() ? 0.0 : platefit::median(it->second);
}

void Timings::print(std::ostream& out) const
{
    char line[128];
    std::snprintf(line, sizeof line, "%-40s %12s %8s\n", "step", "median ms", "samples");
    out << line;
    for (const std::string& row : m_order) {
        std::snprintf(line, sizeof line, "%-40s %12.4f %8zu\n", row.c_str(), median(row),
                      m_series.at(row).size());
        out << line;
    }
}

TemporaryFile::TemporaryFile(const std::string& name, const std::filesystem::path& folder)
    : m_path((folder.empty() ? std::filesystem::temp_directory_path() : folder) /
             ("platefit_bench_" +
              std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) + "_" + name))
{
}

TemporaryFile::~TemporaryFile()
{
    std::error_code ignored;
    std::filesystem::remove(m_path, ignored);
}

} // namespace platefit
