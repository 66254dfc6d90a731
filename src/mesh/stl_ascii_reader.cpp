// Reading ASCII STL (stl_reading.h).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>
#include <string>

#include "core/file_io.h"
#include "mesh/detail/stl_reading.h"

namespace platefit::stl_reading {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// keyword is lower case.
bool equalsIgnoreCase(std::string_view word, std::string_view keyword)
{
    return word.size() == keyword.size() &&
           std::equal(word.begin(), word.end(), keyword.begin(),
                      [](char x, char y) { return std::tolower(static_cast<unsigned char>(x)) == y; });
}

// The ASCII grammar: solid name, { facet normal n n n, outer loop,
// 3 x vertex x y z, endloop, endfacet }, endsolid name; possibly several solids.
class AsciiStlParser {
public:
    AsciiStlParser(std::string_view text, const std::filesystem::path& path, StlCorners corners)
        : m_text(text), m_path(path), m_triangles(text.size() / 250, corners)
    {
    }

    Expected<WeldedMesh> parse(std::size_t* nonFiniteDropped)
    {
        while (true) {
            const std::string_view word = next();
            if (word.empty()) {
                break;
            }
            if (!equalsIgnoreCase(word, "solid")) {
                return unexpected(word, "'solid'");
            }
            skipName();
            if (auto status = parseSolid(); !status) {
                return fail(status.error());
            }
        }
        return m_triangles.finish(nonFiniteDropped);
    }

private:
    Status parseSolid()
    {
        while (true) {
            const std::string_view word = next();
            if (word.empty()) {
                return fail(where() + "file ends before 'endsolid'");
            }
            if (equalsIgnoreCase(word, "endsolid")) {
                skipName();
                return Done{};
            }
            if (!equalsIgnoreCase(word, "facet")) {
                return unexpected(word, "'facet' or 'endsolid'");
            }
            if (auto status = parseFacet(); !status) {
                return status;
            }
        }
    }

    Status parseFacet()
    {
        glm::vec3 normal; // recomputed from the corners; read only to check the syntax
        Status status = expect("normal");
        if (status) {
            status = readVector(normal);
        }
        if (status) {
            status = expect("outer");
        }
        if (status) {
            status = expect("loop");
        }
        glm::vec3 corners[3];
        for (int k = 0; k < 3 && status; ++k) {
            const std::string_view word = next();
            if (!equalsIgnoreCase(word, "vertex")) {
                return unexpected(word, "'vertex' (a facet has 3 vertices, this one has " +
                                            std::to_string(k) + ")");
            }
            status = readVector(corners[k]);
        }
        if (status) {
            status = expect("endloop");
        }
        if (status) {
            status = expect("endfacet");
        }
        if (status) {
            m_triangles.add(corners[0], corners[1], corners[2]);
        }
        return status;
    }

    Status readVector(glm::vec3& v)
    {
        for (int k = 0; k < 3; ++k) {
            std::string_view word = next();
            if (word.empty()) {
                return unexpected(word, "a number");
            }
            std::string_view digits = word.front() == '+' ? word.substr(1) : word;
            const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v[k]);
            // Out-of-range values are not NaN: they become Inf and are dropped as such.
            if (ec == std::errc::result_out_of_range) {
                const float infinity = std::numeric_limits<float>::infinity();
                v[k] = digits.front() == '-' ? -infinity : infinity;
            } else if (ec != std::errc() || end != digits.data() + digits.size()) {
                return fail(where() + "'" + std::string(word) + "' is not a number");
            }
        }
        return Done{};
    }

    Status expect(std::string_view keyword)
    {
        const std::string_view word = next();
        if (!equalsIgnoreCase(word, keyword)) {
            return unexpected(word, "'" + std::string(keyword) + "'");
        }
        return Done{};
    }

    Error unexpected(std::string_view word, const std::string& wanted) const
    {
        if (word.empty()) {
            return fail(where() + "file ends where " + wanted + " should follow");
        }
        std::string shown(word.substr(0, 40));
        if (word.size() > 40) {
            shown += "...";
        }
        return fail(where() + "expected " + wanted + ", found '" + shown + "'");
    }

    std::string where() const
    {
        return "cannot read " + quotedPath(m_path) + ": line " + std::to_string(m_tokenLine) + ": ";
    }

    std::string_view next()
    {
        while (m_pos < m_text.size() && isSpace(m_text[m_pos])) {
            m_line += m_text[m_pos] == '\n';
            ++m_pos;
        }
        const std::size_t start = m_pos;
        while (m_pos < m_text.size() && !isSpace(m_text[m_pos])) {
            ++m_pos;
        }
        m_tokenLine = m_line;
        return m_text.substr(start, m_pos - start);
    }

    // A solid's name is the rest of its line; a file written on one line has
    // its first keyword there, so the name stops at it.
    void skipName()
    {
        while (true) {
            const std::size_t pos = m_pos;
            const std::size_t line = m_line;
            const std::string_view word = next();
            const bool keyword = equalsIgnoreCase(word, "facet") || equalsIgnoreCase(word, "endsolid") ||
                                 equalsIgnoreCase(word, "solid");
            if (word.empty() || m_line != line || keyword) {
                m_pos = pos;
                m_line = line;
                return;
            }
        }
    }

    std::string_view m_text;
    const std::filesystem::path& m_path;
    TriangleCollector m_triangles;
    std::size_t m_pos = 0;
    std::size_t m_line = 1;
    std::size_t m_tokenLine = 1;
};

} // namespace

bool startsWithSolid(std::string_view bytes)
{
    const auto first = std::find_if_not(bytes.begin(), bytes.end(), isSpace);
    const std::string_view rest(first, bytes.end());
    return rest.size() >= 5 && equalsIgnoreCase(rest.substr(0, 5), "solid") &&
           (rest.size() == 5 || isSpace(rest[5]));
}

bool looksLikeText(std::string_view bytes)
{
    const std::string_view head = bytes.substr(0, 1024);
    return std::none_of(head.begin(), head.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u < 0x20 && !isSpace(c);
    });
}

Expected<WeldedMesh> parseAsciiStl(std::string_view text, const std::filesystem::path& path,
                                   StlCorners corners, std::size_t* nonFiniteDropped)
{
    return AsciiStlParser(text, path, corners).parse(nonFiniteDropped);
}

} // namespace platefit::stl_reading
