// What the report says, apart from how it is written: its title, the blocks
// before its first section, then its sections (the bone, the fracture lines,
// the plates' summary, one per plate), each a heading and blocks of text,
// warnings, tables and pictures. Built once from the ReportDocument
// (reportPage) and written as Markdown (report_markdown.h) or as one HTML page
// (report_html.h), so the formats never say different things.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "report/detail/report_document.h"

namespace platefit {

// A run of text in one style; a line of text is a few of them.
struct TextSpan {
    enum class Style { Plain, Strong, Code };
    std::string text;
    Style style = Style::Plain;
};
using RichText = std::vector<TextSpan>;

RichText plain(std::string text);
RichText strong(std::string text);
RichText code(std::string text);
RichText operator+(RichText first, const RichText& second);

struct Paragraph {
    RichText text;
};

// Read before anything else: "Warning: the bone changed since ...".
struct WarningNote {
    std::string text;
};

struct Table {
    enum class Align { Left, Right, Centre };
    struct Column {
        std::string header; // all empty: a table of labels and values
        Align align = Align::Left;
    };
    std::vector<Column> columns;
    std::vector<std::vector<RichText>> rows; // each as many cells as columns
};

struct Picture {
    std::string alt; // "Plate 1, M-4322"
    ReportPicture image;
    std::string caption;
};

using ReportBlock = std::variant<Paragraph, WarningNote, Table, Picture>;

struct ReportSection {
    std::string heading;
    std::vector<ReportBlock> blocks;
    bool plate = false; // a plate's: printed on a page of its own, its picture and tables together
};

struct ReportPage {
    std::string title;
    std::vector<ReportBlock> opening; // the plan, the date, the version, warnings
    std::vector<ReportSection> sections;
};

ReportPage reportPage(const ReportDocument& document);

// One plate's section (reportPage's part for it).
ReportSection plateSection(const ReportPlate& plate, const std::string& pictureLegend);

} // namespace platefit
