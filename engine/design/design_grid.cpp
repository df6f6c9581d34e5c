#include "engine/design/design_grid.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <thread>

#include "engine/design/design_table.h"
#include "engine/io/csv_table.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

namespace {

int steps_per_turn(double step) {
  const double n = 2.0 * kPi / step;
  if (!(step > 0) || std::abs(n - std::round(n)) > 1e-6)
    throw UserError(
        fmt::format("--step-deg {:g}: must divide 360 deg into whole steps", rad_to_deg(step)));
  return static_cast<int>(std::round(n));
}

std::string grid_header(const Project& p) {
  return "index" + link_degree_header(p) + ",score,diverged\n";
}

std::string grid_row(long index, const std::vector<double>& d, double score) {
  // The score in shortest round-trip form: a resumed grid reads back the same doubles.
  const std::string s = std::isfinite(score) ? fmt::format("{}", score) : std::string();
  return std::to_string(index) + degree_cells(d) + "," + s + "," +
         (std::isfinite(score) ? "0" : "1") + "\n";
}

}  // namespace

std::vector<std::vector<double>> grid_designs(const Project& p, double step) {
  const int n = steps_per_turn(step);
  std::vector<int> free;
  for (size_t i = 0; i < p.links.size(); ++i)
    if (!(i < p.design.frozen.size() && p.design.frozen[i])) free.push_back(static_cast<int>(i));
  double total = std::pow(static_cast<double>(n), static_cast<double>(free.size()));
  if (total > 1e6)
    throw UserError(fmt::format(
        "--step-deg {:g}: {} free links make {:.3g} designs; the grid takes at most 10^6",
        rad_to_deg(step), free.size(), total));
  std::vector<std::vector<double>> out;
  std::vector<int> digit(free.size(), 0);
  for (;;) {
    std::vector<double> d = p.design.orientation;
    for (size_t k = 0; k < free.size(); ++k) d[static_cast<size_t>(free[k])] = digit[k] * step;
    out.push_back(std::move(d));
    int k = static_cast<int>(free.size()) - 1;
    while (k >= 0 && ++digit[static_cast<size_t>(k)] == n) digit[static_cast<size_t>(k--)] = 0;
    if (k < 0) break;
  }
  return out;
}

GridResult run_grid(const Project& p, const ObjectiveFactory& make, const GridOptions& o) {
  GridResult r;
  r.designs = grid_designs(p, o.step);
  const long total = static_cast<long>(r.designs.size());
  const fs::path csv = fs::path(o.out_dir) / "grid.csv";
  std::string text = grid_header(p);
  if (o.resume && fs::exists(csv)) {
    const std::string written = read_file(csv);
    const CsvTable t = parse_csv(written, csv.string());
    if (text != written.substr(0, text.size()))
      throw UserError(csv.string() + ": the header is not this project's grid; use a new --out");
    for (size_t k = 0; k < t.rows.size(); ++k) {
      const long index = static_cast<long>(t.rows[k][0]);
      bool same = index == static_cast<long>(k) && index < total;
      for (size_t i = 0; same && i < p.links.size(); ++i)
        same = std::abs(t.rows[k][i + 1] - rad_to_deg(r.designs[static_cast<size_t>(index)][i])) <
               1e-6;
      if (!same)
        throw UserError(fmt::format(
            "{}:{}: row {} is not design {} of this grid (another --step-deg?); use a new --out",
            csv.string(), t.row_lines[k], k, k));
      const double score = t.rows[k][1 + p.links.size()];
      r.scores.push_back(score);
      text += grid_row(index, r.designs[static_cast<size_t>(index)], score);
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  const long start = static_cast<long>(r.scores.size());
  const long chunk = std::max<long>(64, total / 100);
  long budget = o.stop_after > 0 ? o.stop_after : total;
  while (static_cast<long>(r.scores.size()) < total && budget > 0) {
    const long from = static_cast<long>(r.scores.size()),
               to = std::min({total, from + chunk, from + budget});
    std::vector<double> scores(static_cast<size_t>(to - from),
                               std::numeric_limits<double>::quiet_NaN());
    std::atomic<long> next{from};
    auto worker = [&] {
      std::unique_ptr<DesignObjective> objective = make();
      for (long k; (k = next.fetch_add(1)) < to;)
        if (std::optional<double> s = objective->score(r.designs[static_cast<size_t>(k)]))
          scores[static_cast<size_t>(k - from)] = *s;
    };
    std::vector<std::thread> pool;
    for (int w = 0; w < std::max(1, o.workers); ++w) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
    for (long k = from; k < to; ++k) {
      r.scores.push_back(scores[static_cast<size_t>(k - from)]);
      text += grid_row(k, r.designs[static_cast<size_t>(k)], r.scores.back());
    }
    write_file_atomic(csv, text);
    budget -= to - from;
    if (o.progress) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const long done = to - start, left = total - to;
      o.progress(fmt::format(
          "grid: {}/{} designs, {:.0f} s, ETA {:.0f} s", to, total, wall,
          done > 0 ? wall / static_cast<double>(done) * static_cast<double>(left) : 0.0));
    }
  }
  for (long k = 0; k < static_cast<long>(r.scores.size()); ++k)
    if (std::isfinite(r.scores[static_cast<size_t>(k)]) &&
        (r.best < 0 || r.scores[static_cast<size_t>(k)] > r.scores[static_cast<size_t>(r.best)]))
      r.best = k;
  r.finished = static_cast<long>(r.scores.size()) == total;
  return r;
}

}  // namespace squama
