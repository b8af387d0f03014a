#include "arena/arena_scene.hpp"

#include <cstdint>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wmr::ui {

double ArenaView::metresPerPixel() const {
  return std::max((x_max - x_min) / width_px, (y_max - y_min) / height_px);
}

std::array<double, 2> ArenaView::toPixel(double x, double y) const {
  const double m = metresPerPixel();
  const double cx = 0.5 * (x_min + x_max), cy = 0.5 * (y_min + y_max);
  return {0.5 * width_px + (x - cx) / m, 0.5 * height_px - (y - cy) / m};
}

ArenaView ArenaView::fitting(const RunLog& log, int width_px, int height_px) {
  ArenaView v;
  v.width_px = width_px;
  v.height_px = height_px;
  if (log.samples.empty()) return v;
  v.x_min = v.y_min = 1e300;
  v.x_max = v.y_max = -1e300;
  for (const Sample& s : log.samples) {
    v.x_min = std::min(v.x_min, std::min(s.x, s.x_r));
    v.x_max = std::max(v.x_max, std::max(s.x, s.x_r));
    v.y_min = std::min(v.y_min, std::min(s.y, s.y_r));
    v.y_max = std::max(v.y_max, std::max(s.y, s.y_r));
  }
  const double margin = 0.3;  // [m]: room for the robot's body at the edge
  v.x_min -= margin;
  v.x_max += margin;
  v.y_min -= margin;
  v.y_max += margin;
  return v;
}

namespace {

class Builder {
 public:
  explicit Builder(std::vector<Vertex>& out) : out_(out) {}

  void triangle(double ax, double ay, double bx, double by, double cx, double cy, Rgba c) {
    out_.push_back({static_cast<float>(ax), static_cast<float>(ay), c});
    out_.push_back({static_cast<float>(bx), static_cast<float>(by), c});
    out_.push_back({static_cast<float>(cx), static_cast<float>(cy), c});
  }

  /// A wide segment as two triangles (a core profile refuses glLineWidth > 1).
  void segment(double ax, double ay, double bx, double by, double width, Rgba c) {
    const double dx = bx - ax, dy = by - ay, len = std::hypot(dx, dy);
    if (len == 0) return;
    const double nx = -dy / len * 0.5 * width, ny = dx / len * 0.5 * width;
    triangle(ax + nx, ay + ny, bx + nx, by + ny, bx - nx, by - ny, c);
    triangle(ax + nx, ay + ny, bx - nx, by - ny, ax - nx, ay - ny, c);
  }

  void disc(double cx, double cy, double radius, Rgba c, int pieces = 40) {
    for (int i = 0; i < pieces; ++i) {
      const double a0 = 2 * std::numbers::pi * i / pieces, a1 = 2 * std::numbers::pi * (i + 1) / pieces;
      triangle(cx, cy, cx + radius * std::cos(a0), cy + radius * std::sin(a0), cx + radius * std::cos(a1),
               cy + radius * std::sin(a1), c);
    }
  }

  /// A rectangle centred at (cx, cy), `length` along heading θ and `width` across.
  void box(double cx, double cy, double theta, double length, double width, Rgba c) {
    const double ux = std::cos(theta) * 0.5 * length, uy = std::sin(theta) * 0.5 * length;
    const double vx = -std::sin(theta) * 0.5 * width, vy = std::cos(theta) * 0.5 * width;
    triangle(cx + ux + vx, cy + uy + vy, cx - ux + vx, cy - uy + vy, cx - ux - vx, cy - uy - vy, c);
    triangle(cx + ux + vx, cy + uy + vy, cx - ux - vx, cy - uy - vy, cx + ux - vx, cy + uy - vy, c);
  }

  /// The robot: body disc around the centre of mass, wheels on the axle d behind it, heading wedge.
  void robot(double x, double y, double theta, const RobotParams& p, Rgba body, Rgba dark) {
    const double L = p.half_track_m, r = p.wheel_radius_m, d = p.com_offset_m;
    const double ax = x - d * std::cos(theta), ay = y - d * std::sin(theta);  // axle midpoint
    const double body_radius = L * 0.9;
    for (const double side : {1.0, -1.0}) {
      const double wx = ax - side * L * std::sin(theta), wy = ay + side * L * std::cos(theta);
      box(wx, wy, theta, 2 * r, 0.25 * L, dark);
    }
    disc(x, y, body_radius, body);
    const double tip = body_radius * 0.95, back = body_radius * 0.35, half = body_radius * 0.35;
    triangle(x + tip * std::cos(theta), y + tip * std::sin(theta),
             x + back * std::cos(theta) - half * std::sin(theta), y + back * std::sin(theta) + half * std::cos(theta),
             x + back * std::cos(theta) + half * std::sin(theta), y + back * std::sin(theta) - half * std::cos(theta),
             dark);
  }

 private:
  std::vector<Vertex>& out_;
};

}  // namespace

double gridStep(double extent_m) {
  double step = 0.5;  // [m]
  for (int i = 0; extent_m / step > static_cast<double>(kMaxGridLines) && i < 2000; ++i)
    step *= (i % 3 == 1) ? 2.5 : 2.0;  // 0.5, 1, 2.5, 5, 10, 25, 50, …
  return step;
}

std::vector<Vertex> buildArena(const RunLog& log, std::size_t k, const RobotParams& robot, const ArenaView& view) {
  std::vector<Vertex> out;
  if (log.samples.empty()) return out;
  k = std::min(k, log.samples.size() - 1);
  out.reserve(4000);
  Builder b(out);
  const double px = view.metresPerPixel();

  // Grid every 0.5 m, with the axes darker; on a larger arena the step grows (1, 2.5, 5 per decade) so that
  // there are at most kMaxGridLines lines per axis across the run's extent whatever its size, and none
  // at all when the extent is not a finite number. The lines cover the whole viewport, not only the
  // run's extent: a viewport of another shape than the run shows more of the arena on one axis.
  const Rgba grid{0.85f, 0.85f, 0.85f, 1.0f}, axis{0.6f, 0.6f, 0.6f, 1.0f};
  const double extent = std::max(view.x_max - view.x_min, view.y_max - view.y_min);
  if (std::isfinite(extent) && extent > 0.0 && std::isfinite(px) && px > 0.0) {
    const double step = gridStep(extent);
    const double cx = 0.5 * (view.x_min + view.x_max), cy = 0.5 * (view.y_min + view.y_max);
    const double half_w = 0.5 * view.width_px * px, half_h = 0.5 * view.height_px * px;
    const double vx0 = cx - half_w, vx1 = cx + half_w, vy0 = cy - half_h, vy1 = cy + half_h;
    // A viewport far longer than wide asks for more lines across its long side: about 60 times
    // its aspect ratio (a 7680 × 120 view: 3 840). At most 4 097, centred on the view (the run is
    // in the middle), so that a number that is not finite or absurd cannot ask for millions.
    const auto each_line = [&](double lo, double hi, const auto& draw) {
      const double half = std::min(2048.0, std::ceil(0.5 * (hi - lo) / step) + 1.0);
      const double centre = std::round(0.5 * (lo + hi) / step) * step;
      for (int i = -static_cast<int>(half); i <= static_cast<int>(half); ++i) {
        const double g = centre + static_cast<double>(i) * step;
        if (g >= lo && g <= hi) draw(g);
      }
    };
    each_line(vx0, vx1, [&](double gx) {
      b.segment(gx, vy0 - step, gx, vy1 + step, 1.5 * px, std::abs(gx) < 1e-9 * step ? axis : grid);
    });
    each_line(vy0, vy1, [&](double gy) {
      b.segment(vx0 - step, gy, vx1 + step, gy, 1.5 * px, std::abs(gy) < 1e-9 * step ? axis : grid);
    });
  }

  // The whole reference path, then the robot's trail so far. A sample closer than half a pixel to
  // the last one drawn adds nothing visible: it is skipped (the last sample always ends the line),
  // so that a long run at a fine T0 costs the pixels of its path, not its samples.
  const Rgba reference{0.35f, 0.35f, 0.35f, 1.0f}, trail{0.12f, 0.31f, 0.61f, 1.0f};
  const double min_step_sq = 0.25 * px * px;  // half a pixel, squared
  const auto path = [&](double Sample::*xs, double Sample::*ys, std::size_t last, double width, const Rgba& colour) {
    std::size_t from = 0;
    for (std::size_t i = 1; i <= last; ++i) {
      const Sample &a = log.samples[from], &c = log.samples[i];
      const double dx = c.*xs - a.*xs, dy = c.*ys - a.*ys;
      if (i < last && dx * dx + dy * dy < min_step_sq) continue;
      b.segment(a.*xs, a.*ys, c.*xs, c.*ys, width, colour);
      from = i;
    }
  };
  path(&Sample::x_r, &Sample::y_r, log.samples.size() - 1, 2.0 * px, reference);
  path(&Sample::x, &Sample::y, k, 3.0 * px, trail);

  const Sample& s = log.samples[k];
  b.robot(s.x_r, s.y_r, s.theta_r, robot, Rgba{0.5f, 0.5f, 0.5f, 0.35f}, Rgba{0.3f, 0.3f, 0.3f, 0.35f});
  b.robot(s.x, s.y, s.theta, robot, kRobotColour, Rgba{0.15f, 0.15f, 0.15f, 1.0f});
  return out;
}

ArenaFrame arenaFrame(const RunLog* log, std::size_t k, const RobotParams& robot, int width_px, int height_px) {
  if (log == nullptr || log->samples.empty()) return {ArenaView{0, 1, 0, 1, width_px, height_px}, {}};
  ArenaFrame frame{ArenaView::fitting(*log, width_px, height_px), {}};
  frame.triangles = buildArena(*log, std::min(k, log->samples.size() - 1), robot, frame.view);
  return frame;
}

}  // namespace wmr::ui
