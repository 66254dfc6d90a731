// Writing the report in its format (see report_output.h).
#include "report/detail/report_output.h"

#include "core/file_io.h"
#include "core/text_case.h"
#include "report/detail/report_html.h"
#include "report/detail/report_markdown.h"
#include "report/detail/report_page.h"
#include "report/detail/report_pdf.h"
#include "report/detail/report_pictures.h"

namespace platefit {

Expected<ReportFormat> reportFormatOf(const std::filesystem::path& out)
{
    const std::string extension = lowercase(out.extension().string());
    if (extension == ".md") {
        return ReportFormat::Markdown;
    }
    if (extension == ".html" || extension == ".htm") {
        return ReportFormat::Html;
    }
    if (extension == ".pdf") {
        return ReportFormat::Pdf;
    }
    return fail("--out '" + out.string() + "': a report is .md (Markdown), .html (one page) or .pdf, not '" +
                (extension.empty() ? out.filename().string() : extension) + "'");
}

namespace {

// Each picture as a PNG beside the Markdown, named in the document.
Status writePicturesBeside(ReportDocument& document, const std::filesystem::path& out)
{
    for (ReportPlate& plate : document.plates) {
        if (!plate.picture) {
            continue;
        }
        const std::filesystem::path png = picturePath(out, plate.number, plate.planned.id);
        if (Status written = writeFileAtomically(png, plate.picture->png); !written) {
            return written;
        }
        plate.picture->fileName = png.filename().string();
    }
    return Done{};
}

} // namespace

Status writeReport(ReportDocument& document, const ReportTarget& target)
{
    if (target.format == ReportFormat::Markdown) {
        if (Status pictures = writePicturesBeside(document, target.out); !pictures) {
            return pictures;
        }
        return writeFileAtomically(target.out, reportMarkdown(reportPage(document)));
    }
    const std::string html = reportHtml(reportPage(document));
    return target.format == ReportFormat::Html ? writeFileAtomically(target.out, html)
                                               : printPdf(target.printer, html, target.out);
}

} // namespace platefit
