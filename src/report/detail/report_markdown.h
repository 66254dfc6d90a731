// The report as Markdown (REPORT.md): what report_page.h says, a picture as a
// link to its PNG beside the file.
#pragma once

#include <string>

#include "report/detail/report_page.h"

namespace platefit {

std::string reportMarkdown(const ReportPage& page);

} // namespace platefit
