// Writing the report's page as HTML (see report_html.h).
#include "report/detail/report_html.h"

#include <sstream>

#include "report/detail/base64.h"

namespace platefit {

namespace {

// On screen a readable column; printed, A4 pages with the plates' pictures
// and tables on a page each, and the table shading printed too.
constexpr std::string_view kStyle = R"(
body { font: 11pt/1.4 "DejaVu Sans", Arial, sans-serif; color: #222; max-width: 62em; margin: 2em auto; padding: 0 1em; }
h1 { font-size: 1.5em; margin: 0 0 0.6em; }
h2 { font-size: 1.2em; margin: 1.2em 0 0.5em; border-bottom: 1px solid #bbb; }
table { border-collapse: collapse; margin: 0.5em 0 0.8em; }
th, td { border: 1px solid #bbb; padding: 0.15em 0.5em; text-align: left; vertical-align: top; }
th { background: #eee; }
.right { text-align: right; }
.centre { text-align: center; }
code { font-family: "DejaVu Sans Mono", monospace; font-size: 0.95em; }
.warning { border-left: 4px solid #c60; background: #fff3e0; padding: 0.4em 0.8em; }
figure { margin: 0.5em 0; }
figure img { display: block; width: 100%; max-width: 800px; height: auto; }
figcaption { font-style: italic; font-size: 0.9em; }
@page { size: A4; margin: 15mm 15mm 15mm 15mm; }
@media print {
  body { font-size: 8.5pt; line-height: 1.25; max-width: none; margin: 0; padding: 0; }
  * { print-color-adjust: exact; -webkit-print-color-adjust: exact; }
  section.plate { break-before: page; break-inside: avoid; }
  th, td { padding: 0.05em 0.4em; }
  figure img { width: 110mm; }
  h2 { break-after: avoid; }
  table, figure, tr { break-inside: avoid; }
}
)";

std::string htmlOf(const RichText& text)
{
    std::string result;
    for (const TextSpan& span : text) {
        switch (span.style) {
        case TextSpan::Style::Plain: result += htmlText(span.text); break;
        case TextSpan::Style::Strong: result += "<strong>" + htmlText(span.text) + "</strong>"; break;
        case TextSpan::Style::Code: result += "<code>" + htmlText(span.text) + "</code>"; break;
        }
    }
    return result;
}

std::string_view alignClass(Table::Align align)
{
    switch (align) {
    case Table::Align::Right: return " class=\"right\"";
    case Table::Align::Centre: return " class=\"centre\"";
    case Table::Align::Left: break;
    }
    return "";
}

void writeTable(std::ostream& out, const Table& table)
{
    out << "<table>\n";
    bool labelled = true; // no header: a table of labels and values
    for (const Table::Column& column : table.columns) {
        labelled = labelled && column.header.empty();
    }
    if (!labelled) {
        out << "<thead><tr>";
        for (const Table::Column& column : table.columns) {
            out << "<th" << alignClass(column.align) << ">" << htmlText(column.header) << "</th>";
        }
        out << "</tr></thead>\n";
    }
    out << "<tbody>\n";
    for (const auto& row : table.rows) {
        out << "<tr>";
        for (std::size_t i = 0; i < row.size() && i < table.columns.size(); ++i) {
            out << "<td" << alignClass(table.columns[i].align) << ">" << htmlOf(row[i]) << "</td>";
        }
        out << "</tr>\n";
    }
    out << "</tbody>\n</table>\n";
}

void writeBlock(std::ostream& out, const ReportBlock& block)
{
    if (const auto* paragraph = std::get_if<Paragraph>(&block)) {
        out << "<p>" << htmlOf(paragraph->text) << "</p>\n";
    } else if (const auto* warning = std::get_if<WarningNote>(&block)) {
        out << "<p class=\"warning\"><strong>Warning:</strong> " << htmlText(warning->text) << "</p>\n";
    } else if (const auto* table = std::get_if<Table>(&block)) {
        writeTable(out, *table);
    } else {
        const auto& picture = std::get<Picture>(block);
        out << "<figure><img alt=\"" << htmlText(picture.alt) << "\" src=\"data:image/png;base64,"
            << base64(picture.image.png) << "\">\n<figcaption>" << htmlText(picture.caption)
            << "</figcaption></figure>\n";
    }
}

} // namespace

std::string htmlText(std::string_view text)
{
    std::string escaped;
    escaped.reserve(text.size());
    for (const char c : text) {
        switch (c) {
        case '&': escaped += "&amp;"; break;
        case '<': escaped += "&lt;"; break;
        case '>': escaped += "&gt;"; break;
        case '"': escaped += "&quot;"; break;
        case '\'': escaped += "&#39;"; break;
        default: escaped += c;
        }
    }
    return escaped;
}

std::string reportHtml(const ReportPage& page)
{
    std::ostringstream out;
    out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
        << htmlText(page.title) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n<h1>"
        << htmlText(page.title) << "</h1>\n";
    for (const ReportBlock& block : page.opening) {
        writeBlock(out, block);
    }
    for (const ReportSection& section : page.sections) {
        out << "<section" << (section.plate ? " class=\"plate\"" : "") << ">\n<h2>"
            << htmlText(section.heading) << "</h2>\n";
        for (const ReportBlock& block : section.blocks) {
            writeBlock(out, block);
        }
        out << "</section>\n";
    }
    out << "</body>\n</html>\n";
    return out.str();
}

} // namespace platefit
