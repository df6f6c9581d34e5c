// A line chart of CSV columns: y columns against an x column, with axes,
// round ticks, grid, a legend (for more than one series) and a title. Data is mapped into a plot
// box of kPlotWidth x kPlotHeight chart units (origin at the lower left), so the picture keeps its
// proportions whatever the data ranges are.
#pragma once

#include <string>
#include <vector>

#include "engine/io/csv_table.h"
#include "engine/scene/scene.h"

namespace squama::scene {

inline constexpr double kPlotWidth = 1.6;
inline constexpr double kPlotHeight = 1.0;

struct ChartAxes {
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;  // data range shown (tick-rounded)
  std::vector<double> x_ticks, y_ticks;           // inside the range, ends included
  Vec2 to_chart(double x, double y) const {
    return {kPlotWidth * (x - x_lo) / (x_hi - x_lo), kPlotHeight * (y - y_lo) / (y_hi - y_lo)};
  }
};

// The axes curves_scene uses for these columns (NaN cells are skipped).
ChartAxes chart_axes(const CsvTable& table, int x_column, const std::vector<int>& y_columns);
// Tick-rounded axes covering [x_lo, x_hi] x [y_lo, y_hi] (non-finite ranges become [0, 1]).
ChartAxes axes_for_ranges(double x_lo, double x_hi, double y_lo, double y_hi);
// The grid, ticks with their labels, and the two axis lines of a chart.
void draw_chart_axes(Scene& scene, const ChartAxes& axes);

// Every numeric column other than `x_column`.
std::vector<int> numeric_columns_except(const CsvTable& table, int x_column);

// Throws UserError when a column index is out of range or no y column is given.
// Series i is drawn in palette::series(first_colour + i).
Scene curves_scene(const CsvTable& table, int x_column, const std::vector<int>& y_columns,
                   const std::string& title = "", int first_colour = 0);

}  // namespace squama::scene
