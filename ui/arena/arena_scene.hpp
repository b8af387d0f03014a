#pragma once
// The robot view's content as plain triangles in world coordinates [m]: grid, reference path,
// the robot's trail up to a time, the reference ("virtual") robot as a ghost and the robot with its
// wheels and heading. No GL here: the same triangles feed the window and the offscreen renderer,
// and tests can check where things are.

#include <array>
#include <cstddef>
#include <vector>

#include "model/robot_params.hpp"
#include "sim/run_log.hpp"

namespace wmr::ui {

struct Rgba {
  float r, g, b, a;
};

/// Colours the tests look for.
inline constexpr Rgba kRobotColour{0.90f, 0.47f, 0.08f, 1.0f};
inline constexpr Rgba kBackground{0.97f, 0.97f, 0.97f, 1.0f};

struct Vertex {
  float x, y;  ///< world [m]
  Rgba colour;
};

/// World window shown in a viewport of the given pixel size, with equal scales on both axes.
struct ArenaView {
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  int width_px = 800, height_px = 600;
  double metresPerPixel() const;
  /// Pixel (column, row from the top) of a world point.
  std::array<double, 2> toPixel(double x, double y) const;
  /// The window that fits the run's reference and robot paths with a margin.
  static ArenaView fitting(const RunLog& log, int width_px, int height_px);
};

/// Triangles (3 vertices each) for sample index k of the run.
std::vector<Vertex> buildArena(const RunLog& log, std::size_t k, const RobotParams& robot, const ArenaView& view);

/// What a viewport of this pixel size shows of sample k (clamped to the run): the fitted view and
/// its triangles; no run (or an empty one) gives an empty scene.
/// At most this many grid lines per axis.
inline constexpr int kMaxGridLines = 60;
/// The grid's step for an arena `extent_m` wide: 0.5 m, or the first of 1, 2.5, 5, 10, 25, … [m]
/// that keeps the lines within kMaxGridLines.
double gridStep(double extent_m);

struct ArenaFrame {
  ArenaView view;
  std::vector<Vertex> triangles;
};
ArenaFrame arenaFrame(const RunLog* log, std::size_t k, const RobotParams& robot, int width_px, int height_px);

}  // namespace wmr::ui
