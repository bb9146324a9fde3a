#include "tests/render/test_scenes.h"

#include <cmath>

namespace satsim::render::test {

car::StepRecord sample_record() {
  car::StepRecord rec;
  rec.time_s = 12.5;
  rec.ego_position_m = 1234.0;
  rec.lead_position_m = 1234.0 + 25.0 + 4.5;
  rec.gap_m = 25.0;
  rec.ego_speed_mps = 25.0;
  rec.lead_speed_mps = 22.0;
  rec.lead_accel_mps2 = -2.0;
  rec.headway_s = 1.0;
  rec.inverse_ttc_per_s = 0.12;
  rec.headway_bin = 3;
  rec.inverse_ttc_bin = 7;
  rec.state_bin = 34;
  rec.pedal_position = 0.42;
  rec.haptic_force_N = 12.0;
  rec.action = 1;
  rec.eyes_on_road = 0;
  return rec;
}

std::vector<car::StepRecord> synthetic_episode() {
  std::vector<car::StepRecord> recs;
  for (int step = 0; step <= 200; ++step) {
    car::StepRecord r;
    r.time_s = step * 0.1;
    r.ego_speed_mps = 20.0;
    r.lead_speed_mps = 20.0 - (r.time_s > 5.0 ? 2.0 : 0.0);
    r.ego_position_m = 20.0 * r.time_s;
    // Headway falls linearly from 2.0 s to below 0.7 s at 8.0 s and stays low.
    r.headway_s = step < 80 ? 2.0 - 1.25 * r.time_s / 8.0 : 0.5;
    r.gap_m = r.headway_s * r.ego_speed_mps;
    r.lead_position_m = r.ego_position_m + r.gap_m + 4.5;
    r.inverse_ttc_per_s = (r.ego_speed_mps - r.lead_speed_mps) / r.gap_m;
    r.pedal_position = 0.3 + 0.2 * std::sin(r.time_s);
    r.action = step >= 30 && step < 150 ? 1 : 0;
    r.haptic_force_N = 10.0 * r.action;
    r.eyes_on_road = step >= 60 && step < 90 ? 0 : 1;
    r.collision = step >= 125 && step < 130 ? 1 : 0;
    recs.push_back(r);
  }
  return recs;
}

GridPicture sample_grid(bool with_heat, bool with_trajectory) {
  GridPicture g;
  g.width = 4;
  g.height = 3;
  g.cells.assign(12, CellKind::open);
  g.cells[0 * 4 + 3] = CellKind::goal;
  g.cells[2 * 4 + 0] = CellKind::start;
  g.cells[1 * 4 + 1] = CellKind::obstacle;
  g.cells[1 * 4 + 3] = CellKind::hazard;
  g.title = "sample world";
  g.action_mask.assign(12, 0);
  g.action_mask[2 * 4 + 3] = kActNorth;             // lower-right: only North (the paper's worked case)
  g.action_mask[2 * 4 + 0] = kActNorth | kActEast;  // start: two choices
  g.action_mask[0 * 4 + 0] = kActEast;
  g.action_mask[1 * 4 + 0] = kActNorth;
  g.action_mask[0 * 4 + 1] = kActEast;
  g.action_mask[0 * 4 + 2] = kActEast;
  g.action_mask[2 * 4 + 1] = kActEast;
  g.action_mask[2 * 4 + 2] = kActEast | kActNorth;
  g.action_mask[1 * 4 + 2] = kActNorth;
  if (with_heat) {
    g.heat_title = "μA";
    g.heat.resize(48);
    for (std::size_t i = 0; i < 48; ++i) g.heat[i] = static_cast<double>(i % 7) / 6.0;
  }
  if (with_trajectory) {
    g.trajectory = {{0, 2}, {0, 1}, {0, 0}, {0, 0}, {1, 0}, {2, 0}, {3, 0}};
    g.collisions = {{0, 0, 0}};  // bumped into the northern border at the top-left cell
  }
  return g;
}

}  // namespace satsim::render::test

namespace satsim::render::test {

LineChart sample_line_chart() {
  LineChart c;
  c.title = "sample line chart";
  c.x_label = "epoch";
  c.y_label = "value (units)";
  c.note = "band: ±1 around the rising line";
  ChartSeries rising{"rising", series_color(0), {}, {}, {}, {}, true};
  ChartSeries flat{"flat", series_color(1), {}, {}, {}, {}, true};
  for (int i = 0; i <= 10; ++i) {
    const double x = 10.0 * i;
    rising.x.push_back(x);
    rising.y.push_back(i);
    rising.lo.push_back(i - 1.0);
    rising.hi.push_back(i + 1.0);
    flat.x.push_back(x);
    flat.y.push_back(2.0);
  }
  c.series = {rising, flat};
  c.marks = {{40.0, series_color(0), "mark at 40"}};
  return c;
}

LineChart sample_category_chart() {
  LineChart c;
  c.title = "sample category chart";
  c.x_label = "arm";
  c.y_label = "metric (units)";
  c.note = "bars: 95 % interval";
  c.categories = {"a", "b", "c"};
  c.series = {{"first", series_color(0), {0, 1, 2}, {1, 2, 3}, {0.5, 1.5, 2.5}, {1.5, 2.5, 3.5}, false},
              {"second", series_color(1), {0, 1, 2}, {3, 2, 1}, {2.0, 1.0, 0.0}, {4.0, 3.0, 2.0}, false}};
  return c;
}

}  // namespace satsim::render::test

namespace satsim::render::test {

PolicyMap sample_policy_map() {
  PolicyMap m;
  m.title = "sample policy";
  m.row_axis = "headway (s)";
  m.col_axis = "inverse TTC (1/s)";
  m.row_edges = {1.0, 2.0};
  m.col_edges = {-0.3, 0.3};
  m.action_names = {"none (0 N)", "small (10 N)", "large (25 N)"};
  m.visited.assign(9, true);
  m.visited[0] = false;
  m.mu_a.assign(3, std::vector<double>(9));
  m.mu_r = m.mu_a;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      const int i = row * 3 + col;
      m.action.push_back((row + col) % 3);
      for (int a = 0; a < 3; ++a) {
        m.mu_a[static_cast<std::size_t>(a)][static_cast<std::size_t>(i)] = a == m.action.back() ? 0.6 : 0.2;
        m.mu_r[static_cast<std::size_t>(a)][static_cast<std::size_t>(i)] = a == m.action.back() ? 0.1 : 0.45;
      }
    }
  return m;
}

}  // namespace satsim::render::test
