// TablePrinter: lays out rows of text cells in aligned columns under a header line.
// The CLI commands use it for their human-readable (non --json) output.
#ifndef PLACEGRAPH_CLIENT_CLI_TABLE_PRINTER_H_
#define PLACEGRAPH_CLIENT_CLI_TABLE_PRINTER_H_

#include <ostream>
#include <string>
#include <vector>

namespace placegraph::cli {

class TablePrinter {
 public:
  enum class Align { kLeft, kRight };
  struct Column {
    std::string header;
    Align align = Align::kLeft;  // numbers read best right-aligned
  };

  explicit TablePrinter(std::vector<Column> columns);

  // One cell per column; a row of another length is a programmer error. Each cell is printed as
  // core::EscapeText writes it: control characters and malformed UTF-8 as \xNN, a backslash as
  // two.
  void AddRow(std::vector<std::string> cells);
  size_t rows() const { return rows_.size(); }

  // Header, a dashed rule, then the rows. Columns are as wide as their widest cell (counted in
  // UTF-8 characters, not bytes), two spaces apart, with no trailing spaces.
  void Print(std::ostream& out) const;

 private:
  void PrintLine(const std::vector<std::string>& cells, const std::vector<size_t>& widths,
                 std::ostream& out) const;

  std::vector<Column> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_TABLE_PRINTER_H_
