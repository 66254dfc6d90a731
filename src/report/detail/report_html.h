// The report as one self-contained HTML page (REPORT.html): what
// report_page.h says, its pictures inside it as data: URIs, its style sheet
// inline, no reference to anything outside it. Printed (a browser's Print, or
// report_pdf.h), it gives A4 pages, each plate on a page of its own with its
// picture and tables together.
#pragma once

#include <string>
#include <string_view>

#include "report/detail/report_page.h"

namespace platefit {

std::string reportHtml(const ReportPage& page);

// Text as HTML shows it, whatever it holds: & < > " ' as character references.
std::string htmlText(std::string_view text);

} // namespace platefit
