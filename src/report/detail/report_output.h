// The report's file, in the format its name asks for: REPORT.md (Markdown,
// a PNG per plate beside it), REPORT.html (one self-contained page) or
// REPORT.pdf (that page printed by headless Chromium).
#pragma once

#include <filesystem>
#include <optional>

#include "core/expected.h"
#include "report/detail/report_document.h"

namespace platefit {

enum class ReportFormat { Markdown, Html, Pdf };

// The format out's extension names (.md, .html or .htm, .pdf, in any case);
// fails with a usage message for any other.
Expected<ReportFormat> reportFormatOf(const std::filesystem::path& out);

struct ReportTarget {
    std::filesystem::path out;
    ReportFormat format = ReportFormat::Markdown;
    std::filesystem::path printer; // for a PDF: findPdfPrinter()'s
};

// Writes the document (for Markdown, its pictures first, each beside it,
// their names then in the document); fails when a file cannot be written or
// the PDF cannot be printed.
Status writeReport(ReportDocument& document, const ReportTarget& target);

} // namespace platefit
