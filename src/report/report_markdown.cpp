// Writing the report's page as Markdown (see report_markdown.h).
#include "report/detail/report_markdown.h"

#include <sstream>

namespace platefit {

namespace {

// Text that stays inside one table cell: '|' escaped, line breaks as spaces.
std::string cellText(const std::string& text)
{
    std::string cell;
    for (const char c : text) {
        if (c == '|') {
            cell += "\\|";
        } else if (c == '\n' || c == '\r') {
            cell += ' ';
        } else {
            cell += c;
        }
    }
    return cell;
}

// A file name as Markdown shows it: `name`, or `` name `` when it holds a backtick.
std::string codeText(const std::string& text)
{
    const bool backtick = text.find('`') != std::string::npos;
    const std::string fence = backtick ? "``" : "`";
    const std::string pad = backtick ? " " : "";
    return fence + pad + cellText(text) + pad + fence;
}

std::string markdownOf(const RichText& text)
{
    std::string result;
    for (const TextSpan& span : text) {
        switch (span.style) {
        case TextSpan::Style::Plain: result += cellText(span.text); break;
        case TextSpan::Style::Strong: result += "**" + cellText(span.text) + "**"; break;
        case TextSpan::Style::Code: result += codeText(span.text); break;
        }
    }
    return result;
}

void writeRow(std::ostream& out, const std::vector<std::string>& cells)
{
    out << '|';
    for (const std::string& cell : cells) {
        out << (cell.empty() ? "" : " " + cell) << " |";
    }
    out << '\n';
}

void writeTable(std::ostream& out, const Table& table)
{
    std::vector<std::string> header;
    std::vector<std::string> alignment;
    for (const Table::Column& column : table.columns) {
        header.push_back(cellText(column.header));
        alignment.push_back(column.align == Table::Align::Right    ? "---:"
                            : column.align == Table::Align::Centre ? ":---:"
                                                                   : "---");
    }
    writeRow(out, header);
    out << '|';
    for (const std::string& align : alignment) {
        out << align << '|';
    }
    out << '\n';
    for (const auto& row : table.rows) {
        std::vector<std::string> cells;
        for (const RichText& cell : row) {
            cells.push_back(markdownOf(cell));
        }
        writeRow(out, cells);
    }
}

void writePicture(std::ostream& out, const Picture& picture)
{
    // A link with spaces or brackets in it is only a link between < and >.
    const std::string& file = picture.image.fileName;
    const bool bare = file.find_first_of(" ()<>") == std::string::npos;
    out << "![" << cellText(picture.alt) << "](" << (bare ? file : "<" + file + ">") << ")\n\n*"
        << cellText(picture.caption) << "*\n";
}

void writeBlock(std::ostream& out, const ReportBlock& block)
{
    if (const auto* paragraph = std::get_if<Paragraph>(&block)) {
        out << markdownOf(paragraph->text) << '\n';
    } else if (const auto* warning = std::get_if<WarningNote>(&block)) {
        out << "> **Warning:** " << cellText(warning->text) << '\n';
    } else if (const auto* table = std::get_if<Table>(&block)) {
        writeTable(out, *table);
    } else {
        writePicture(out, std::get<Picture>(block));
    }
    out << '\n';
}

} // namespace

std::string reportMarkdown(const ReportPage& page)
{
    std::ostringstream out;
    out << "# " << cellText(page.title) << "\n\n";
    for (const ReportBlock& block : page.opening) {
        writeBlock(out, block);
    }
    for (const ReportSection& section : page.sections) {
        out << "## " << cellText(section.heading) << "\n\n";
        for (const ReportBlock& block : section.blocks) {
            writeBlock(out, block);
        }
    }
    return out.str();
}

} // namespace platefit
