#include "client/cli/table_printer.h"

#include <gtest/gtest.h>

#include <sstream>

namespace placegraph::cli {
namespace {

using Align = TablePrinter::Align;

std::string Printed(const TablePrinter& table) {
  std::ostringstream out;
  table.Print(out);
  return out.str();
}

TEST(TablePrinter, ColumnsAreAsWideAsTheirWidestCell) {
  TablePrinter table({{"ROBOT"}, {"KEYFRAMES", Align::kRight}, {"STATE"}});
  table.AddRow({"r1", "7", "ok"});
  table.AddRow({"robot-long", "12345678901", "lost"});
  EXPECT_EQ(Printed(table),
            "ROBOT         KEYFRAMES  STATE\n"
            "----------  -----------  -----\n"
            "r1                    7  ok\n"
            "robot-long  12345678901  lost\n");
}

TEST(TablePrinter, RightAlignedColumnsLineUpOnTheirLastDigit) {
  TablePrinter table({{"N", Align::kRight}});
  table.AddRow({"1"});
  table.AddRow({"100"});
  EXPECT_EQ(Printed(table),
            "  N\n"
            "---\n"
            "  1\n"
            "100\n");
}

TEST(TablePrinter, NoTrailingSpacesAfterShortLastCells) {
  TablePrinter table({{"A"}, {"LONG HEADER"}});
  table.AddRow({"x", ""});
  table.AddRow({"", ""});
  const std::string printed = Printed(table);
  EXPECT_EQ(printed.find(" \n"), std::string::npos) << printed;
  EXPECT_EQ(printed,
            "A  LONG HEADER\n"
            "-  -----------\n"
            "x\n"
            "\n");
}

TEST(TablePrinter, WidthCountsUtf8CharactersNotBytes) {
  TablePrinter table({{"NAME"}, {"N", Align::kRight}});
  table.AddRow({"café", "1"});
  table.AddRow({"hall", "2"});
  EXPECT_EQ(Printed(table),
            "NAME  N\n"
            "----  -\n"
            "café  1\n"
            "hall  2\n");
}

TEST(TablePrinter, HeaderAloneWhenThereAreNoRows) {
  TablePrinter table({{"MAP"}, {"EDGES", Align::kRight}});
  EXPECT_EQ(table.rows(), 0u);
  EXPECT_EQ(Printed(table), "MAP  EDGES\n---  -----\n");
}

TEST(TablePrinter, ControlCharactersAndMalformedBytesArePrintedEscaped) {
  TablePrinter table({{"ROBOT"}, {"N", TablePrinter::Align::kRight}});
  table.AddRow({"\x1b[2Jr1\nfake", "1"});
  table.AddRow({"r\xff", "2"});
  table.AddRow({"r\\xff", "3"});
  std::ostringstream out;
  table.Print(out);
  EXPECT_EQ(out.str(),
            "ROBOT              N\n"
            "-----------------  -\n"
            "\\x1b[2Jr1\\x0afake  1\n"
            "r\\xff              2\n"
            "r\\\\xff             3\n");
}

}  // namespace
}  // namespace placegraph::cli
