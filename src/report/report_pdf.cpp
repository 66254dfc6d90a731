// Printing the report's HTML page to PDF (see report_pdf.h).
#include "report/detail/report_pdf.h"

#include <cctype>
#include <cstdlib>
#include <unistd.h>
#include <utility>

#include "core/file_io.h"
#include "report/detail/child_process.h"

namespace platefit {

namespace {

constexpr std::string_view kPrinter = "chromium-headless-shell";

// A folder of its own under the system's temporary folder, removed with everything in it.
class TemporaryFolder {
public:
    static Expected<TemporaryFolder> create()
    {
        std::error_code error;
        std::string pattern =
            (std::filesystem::temp_directory_path(error) / "platefit-report-XXXXXX").string();
        if (error || mkdtemp(pattern.data()) == nullptr) {
            return fail("cannot make a temporary folder for printing the PDF");
        }
        return TemporaryFolder(pattern);
    }
    TemporaryFolder(TemporaryFolder&& other) noexcept : m_path(std::exchange(other.m_path, {})) {}
    TemporaryFolder& operator=(TemporaryFolder&&) = delete;
    ~TemporaryFolder()
    {
        std::error_code ignored; // nothing more can be done about a folder that stays
        if (!m_path.empty()) {
            std::filesystem::remove_all(m_path, ignored);
        }
    }
    const std::filesystem::path& path() const { return m_path; }

private:
    explicit TemporaryFolder(std::filesystem::path path) : m_path(std::move(path)) {}
    std::filesystem::path m_path;
};

// file:///..., every byte but the unreserved ones and '/' percent-encoded.
std::string fileUrl(const std::filesystem::path& path)
{
    static constexpr std::string_view kHex = "0123456789ABCDEF";
    std::string url = "file://";
    for (const char c : path.string()) {
        const auto byte = static_cast<unsigned char>(c);
        if (std::isalnum(byte) != 0 || std::string_view("/-._~").find(c) != std::string_view::npos) {
            url += c;
        } else {
            url += {'%', kHex[byte >> 4], kHex[byte & 0xf]};
        }
    }
    return url;
}

// The end of the printer's log: what it said before failing.
std::string logTail(const std::filesystem::path& log)
{
    auto text = readWholeFile(log);
    if (!text || text->empty()) {
        return "";
    }
    constexpr std::size_t kTail = 400;
    const std::string tail = text->size() > kTail ? "..." + text->substr(text->size() - kTail) : *text;
    return "; it said: " + tail;
}

} // namespace

Expected<std::filesystem::path> findPdfPrinter()
{
    const char* path = std::getenv("PATH");
    std::string_view folders = path != nullptr ? path : "";
    while (!folders.empty()) {
        const std::size_t colon = folders.find(':');
        const std::string_view folder = folders.substr(0, colon);
        folders = colon == std::string_view::npos ? std::string_view() : folders.substr(colon + 1);
        const std::filesystem::path candidate = std::filesystem::path(folder) / kPrinter;
        if (!folder.empty() && access(candidate.c_str(), X_OK) == 0) {
            return candidate;
        }
    }
    return fail("PDF needs chromium-headless-shell: apt install chromium-headless-shell, or write .html");
}

Status printPdf(const std::filesystem::path& printer, const std::string& html,
                const std::filesystem::path& out)
{
    auto folder = TemporaryFolder::create();
    if (!folder) {
        return Error{folder.error()};
    }
    const std::filesystem::path page = folder->path() / "report.html";
    const std::filesystem::path pdf = folder->path() / "report.pdf";
    if (Status written = writeFileAtomically(page, html); !written) {
        return written;
    }
    const ChildCommand command{printer,
                               {"--headless", "--no-sandbox", "--disable-gpu", "--no-pdf-header-footer",
                                "--user-data-dir=" + (folder->path() / "profile").string(),
                                "--print-to-pdf=" + pdf.string(), fileUrl(page)},
                               folder->path() / "printer.log"};
    if (Status printed = runChild(command); !printed) {
        return fail("cannot print '" + out.string() + "': " + printed.error() + logTail(command.log));
    }
    auto bytes = readWholeFile(pdf);
    if (!bytes || !bytes->starts_with("%PDF-")) {
        return fail("cannot print '" + out.string() + "': " + std::string(kPrinter) + " wrote no PDF" +
                    logTail(command.log));
    }
    return writeFileAtomically(out, *bytes);
}

} // namespace platefit
