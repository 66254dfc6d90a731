// What the benchmarks share: medians, named series of timings printed in the
// order they were first recorded, and temporary files removed when done.
#pragma once

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace platefit {

double median(std::vector<double> values); // 0 for none

class Timings {
public:
    void add(const std::string& row, double ms);
    double median(const std::string& row) const; // 0 for a row never recorded
    bool has(const std::string& row) const { return m_series.count(row) != 0; }
    void print(std::ostream& out) const;

private:
    std::vector<std::string> m_order;
    std::map<std::string, std::vector<double>> m_series;
};

// A file in the temporary folder (or in folder), removed when this goes out of scope.
class TemporaryFile {
public:
    explicit TemporaryFile(const std::string& name, const std::filesystem::path& folder = {});
    ~TemporaryFile();
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    const std::filesystem::path& path() const { return m_path; }

private:
    std::filesystem::path m_path;
};

} // namespace platefit
