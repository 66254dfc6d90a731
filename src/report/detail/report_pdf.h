// The report as PDF (REPORT.pdf): its HTML page printed by headless Chromium
// (Debian's chromium-headless-shell), run as a child process on a copy of the
// page in a temporary folder; the PDF then written atomically to REPORT.pdf.
#pragma once

#include <filesystem>
#include <string>

#include "core/expected.h"

namespace platefit {

// chromium-headless-shell on PATH; fails with how to install it when absent.
Expected<std::filesystem::path> findPdfPrinter();

Status printPdf(const std::filesystem::path& printer, const std::string& html,
                const std::filesystem::path& out);

} // namespace platefit
