#include "client/cli/table_printer.h"

#include <algorithm>
#include <cassert>

#include "service/core/utf8.h"

namespace placegraph::cli {
namespace {

// Characters a terminal shows for `text`: UTF-8 continuation bytes do not start a character.
size_t DisplayWidth(const std::string& text) {
  return static_cast<size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

}  // namespace

TablePrinter::TablePrinter(std::vector<Column> columns) : columns_(std::move(columns)) {
  assert(!columns_.empty());
}

void TablePrinter::AddRow(std::vector<std::string> cells) {
  assert(cells.size() == columns_.size() && "row length differs from the column count");
  // Cells hold ids robots chose: a terminal must not act on them, nor two ids look alike.
  for (std::string& cell : cells) cell = core::EscapeText(cell);
  rows_.push_back(std::move(cells));
}

void TablePrinter::PrintLine(const std::vector<std::string>& cells,
                             const std::vector<size_t>& widths, std::ostream& out) const {
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) {
    const std::string padding(widths[i] - DisplayWidth(cells[i]), ' ');
    if (i > 0) line += "  ";
    if (columns_[i].align == Align::kRight) {
      line += padding + cells[i];
    } else {
      line += cells[i] + padding;
    }
  }
  line.erase(line.find_last_not_of(' ') + 1);
  out << line << '\n';
}

void TablePrinter::Print(std::ostream& out) const {
  std::vector<std::string> headers;
  std::vector<size_t> widths;
  for (const Column& column : columns_) {
    headers.push_back(column.header);
    widths.push_back(DisplayWidth(column.header));
  }
  for (const auto& row : rows_) {
    for (size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], DisplayWidth(row[i]));
  }
  PrintLine(headers, widths, out);
  std::vector<std::string> rule;
  for (size_t width : widths) rule.emplace_back(width, '-');
  PrintLine(rule, widths, out);
  for (const auto& row : rows_) PrintLine(row, widths, out);
}

}  // namespace placegraph::cli
