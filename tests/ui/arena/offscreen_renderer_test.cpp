#include "arena/offscreen_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include <QImage>
#include <gtest/gtest.h>

#include "arena/arena_scene.hpp"
#include "panels/robot_view.hpp"
#include "support/paper_cases.hpp"

namespace wmr::ui {
namespace {

QColor toColour(const Rgba& c) { return QColor::fromRgbF(c.r, c.g, c.b, c.a); }

bool near(const QColor& a, const QColor& b, int tolerance) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

TEST(ArenaViewTest, KeepsEqualScalesAndMapsTheCentreToTheMiddle) {
  ArenaView v{0.0, 4.0, 0.0, 1.0, 800, 600};  // wide window in a 4:3 viewport: x decides the scale
  EXPECT_DOUBLE_EQ(v.metresPerPixel(), 4.0 / 800);
  const auto centre = v.toPixel(2.0, 0.5);
  EXPECT_DOUBLE_EQ(centre[0], 400.0);
  EXPECT_DOUBLE_EQ(centre[1], 300.0);
  const auto up = v.toPixel(2.0, 1.5);  // one metre up is 200 px up
  EXPECT_DOUBLE_EQ(up[1], 100.0);
}

TEST(ArenaSceneTest, TheGridCoversTheWholeViewportNotOnlyTheRunsExtent) {
  // line-2 in a tall robot view: the run decides the scale across, and the view shows more of the
  // arena above and below it; the grid went no further than the run (issue 15, item 6).
  RunLog log;
  const Scenario s = testing::loadPaperCase("line-2");
  testing::simulate(s, &log);
  for (const auto& [w, h] : {std::pair{300, 900}, std::pair{1200, 300}, std::pair{470, 600}, std::pair{160, 120}, std::pair{2000, 200}}) {
    const ArenaView view = ArenaView::fitting(log, w, h);
    const double m = view.metresPerPixel();
    const double cx = 0.5 * (view.x_min + view.x_max), cy = 0.5 * (view.y_min + view.y_max);
    const double top = cy + 0.5 * h * m, bottom = cy - 0.5 * h * m, left = cx - 0.5 * w * m, right = cx + 0.5 * w * m;
    const std::vector<Vertex> scene = buildArena(log, 0, s.robot, view);
    // The grid's lines (and the darker axis lines), by direction: a line is two triangles, long
    // one way and a line's width the other.
    std::vector<double> upright, level;  // x of each vertical line's triangle, y of each horizontal's
    for (std::size_t i = 0; i + 2 < scene.size(); i += 3) {
      const Rgba c = scene[i].colour;
      if (!((c.r == 0.85f && c.g == 0.85f && c.b == 0.85f) || (c.r == 0.6f && c.g == 0.6f && c.b == 0.6f))) continue;
      const auto [x_lo, x_hi] = std::minmax({scene[i].x, scene[i + 1].x, scene[i + 2].x});
      const auto [y_lo, y_hi] = std::minmax({scene[i].y, scene[i + 1].y, scene[i + 2].y});
      if (y_hi - y_lo > 10 * (x_hi - x_lo)) upright.push_back(0.5 * (x_lo + x_hi));
      if (x_hi - x_lo > 10 * (y_hi - y_lo)) level.push_back(0.5 * (y_lo + y_hi));
    }
    ASSERT_FALSE(upright.empty());
    ASSERT_FALSE(level.empty());
    const auto [leftmost, rightmost] = std::minmax_element(upright.begin(), upright.end());
    const auto [lowest, highest] = std::minmax_element(level.begin(), level.end());
    // The reference's ghost robot at the start, (1, 2) at the run's left edge, is whole in view
    // (issue 15, item 6 said it was cut there): its translucent vertices are all inside.
    std::size_t ghost = 0;
    for (const Vertex& v : scene)
      if (v.colour.a < 0.5f) {
        ++ghost;
        EXPECT_TRUE(v.x >= left && v.x <= right && v.y >= bottom && v.y <= top) << w << "x" << h << ": " << v.x << ", " << v.y;
      }
    EXPECT_GT(ghost, 30u);
    const double step = gridStep(std::max(view.x_max - view.x_min, view.y_max - view.y_min));
    // Within one grid step of every edge of the viewport, there is a line.
    EXPECT_GT(*highest, top - step) << w << "x" << h;
    EXPECT_LT(*lowest, bottom + step) << w << "x" << h;
    EXPECT_LT(*leftmost, left + step) << w << "x" << h;
    EXPECT_GT(*rightmost, right - step) << w << "x" << h;
    // And on screen: a grid line in the top and the bottom fifth of the image (a step is at most a
    // fifth of the shorter side here).
    OffscreenArena arena(w, h);
    const QImage image = arena.render(scene, view);
    // Lines of the grid's colour across the view (rows) or down it (columns) in [from, to).
    const auto grid_lines = [&](bool rows, int from, int to) {
      const int along = rows ? image.width() : image.height();
      int lines = 0;
      for (int i = from; i < to; ++i) {
        int grey = 0;
        for (int j = 0; j < along; ++j)
          grey += near(rows ? image.pixelColor(j, i) : image.pixelColor(i, j), QColor::fromRgbF(0.85, 0.85, 0.85), 6);
        lines += grey > along / 2;
      }
      return lines;
    };
    const auto grid_rows = [&](int from, int to) { return grid_lines(true, from, to); };
    const auto grid_columns = [&](int from, int to) { return grid_lines(false, from, to); };
    EXPECT_GT(grid_rows(0, h / 5), 0) << w << "x" << h;
    EXPECT_GT(grid_rows(h - h / 5, h), 0) << w << "x" << h;
    EXPECT_GT(grid_columns(0, w / 5), 0) << w << "x" << h;
    EXPECT_GT(grid_columns(w - w / 5, w), 0) << w << "x" << h;
  }
}

TEST(ArenaSceneTest, AVeryWideViewOfALargeRunHasGridLinesOutToItsEdges) {
  // A run 58 m across (grid step 1 m) in a 1000 × 200 view shows 293 m of arena across.
  RunLog log;
  for (const double a : {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0}) {
    Sample s{};
    s.x = s.x_r = 29.0 * std::cos(a);
    s.y = s.y_r = 29.0 * std::sin(a);
    log.samples.push_back(s);
  }
  const ArenaView view = ArenaView::fitting(log, 1000, 200);
  const double m = view.metresPerPixel(), cx = 0.5 * (view.x_min + view.x_max);
  double leftmost = 1e300, rightmost = -1e300;
  const std::vector<Vertex> scene = buildArena(log, 0, RobotParams{}, view);
  for (std::size_t i = 0; i + 2 < scene.size(); i += 3)
    if (scene[i].colour.r == 0.85f && std::abs(scene[i].y - scene[i + 1].y) + std::abs(scene[i + 1].y - scene[i + 2].y) > 10.0) {
      leftmost = std::min(leftmost, static_cast<double>(scene[i].x));
      rightmost = std::max(rightmost, static_cast<double>(scene[i].x));
    }
  EXPECT_LT(leftmost, cx - 500 * m + 1.0);
  EXPECT_GT(rightmost, cx + 500 * m - 1.0);
}

TEST(OffscreenArenaTest, RobotViewIsNotBlackAndShowsTheRobotWhereItIs) {
  RunLog log;
  const Scenario s = testing::loadPaperCase("infinity-1");
  testing::simulate(s, &log);
  OffscreenArena arena(640, 480);
  EXPECT_FALSE(arena.rendererName().empty());
  const ArenaView view = ArenaView::fitting(log, 640, 480);
  const std::size_t k = log.samples.size() / 3;
  const QImage image = arena.render(buildArena(log, k, s.robot, view), view);
  ASSERT_EQ(image.size(), QSize(640, 480));
  // Not black (the pitfall of a context that silently draws nothing): the corners are background.
  EXPECT_TRUE(near(image.pixelColor(2, 2), toColour(kBackground), 3));
  EXPECT_TRUE(near(image.pixelColor(637, 477), toColour(kBackground), 3));
  // The robot's body colour at its pose, computed independently of the drawing.
  const Sample& at = log.samples[k];
  const auto p = view.toPixel(at.x, at.y);
  EXPECT_TRUE(near(image.pixelColor(static_cast<int>(p[0]), static_cast<int>(p[1])), toColour(kRobotColour), 12))
      << image.pixelColor(static_cast<int>(p[0]), static_cast<int>(p[1])).name().toStdString();
  // And not somewhere else: the robot is small, so its colour covers well under 2 % of the view.
  int orange = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) orange += near(image.pixelColor(x, y), toColour(kRobotColour), 12);
  EXPECT_GT(orange, 50);
  EXPECT_LT(orange, 640 * 480 / 50);
}

TEST(OffscreenArenaTest, GhostReferenceRobotIsTranslucentAtTheReferencePose) {
  RunLog log;
  const Scenario s = testing::loadPaperCase("circle-1");  // at t = 0: robot (2.5, 0), reference (2, 0)
  testing::simulate(s, &log);
  OffscreenArena arena(800, 600);
  const ArenaView view = ArenaView::fitting(log, 800, 600);
  const QImage image = arena.render(buildArena(log, 0, s.robot, view), view);
  const auto ref = view.toPixel(2.0, 0.05);  // inside the ghost's body, off its wheels and wedge
  const QColor ghost = image.pixelColor(static_cast<int>(ref[0]), static_cast<int>(ref[1]));
  EXPECT_FALSE(near(ghost, toColour(kBackground), 10)) << ghost.name().toStdString();
  EXPECT_FALSE(near(ghost, toColour(kRobotColour), 30));
  EXPECT_EQ(ghost.red(), ghost.green()) << "a grey blend";
  const auto robot = view.toPixel(2.5, 0.0);
  EXPECT_TRUE(near(image.pixelColor(static_cast<int>(robot[0]), static_cast<int>(robot[1])), toColour(kRobotColour), 12));
  EXPECT_EQ(image.pixelColor(0, 0).alpha(), 255) << "opaque output (destination alpha kept at 1)";
}

// A resized robot view makes a new arena while the old one still exists, then drops the old one.
// That used to delete the old renderer's GL objects with the new context current: the same names,
// so the new arena lost its program and buffers and the view went blank after any resize.
TEST(OffscreenArenaTest, AnArenaMadeBeforeTheOldOneIsDroppedStillDraws) {
  RunLog log;
  const Scenario s = testing::loadPaperCase("circle-1");
  testing::simulate(s, &log);
  auto old_arena = std::make_unique<OffscreenArena>(320, 240);
  const ArenaView old_view = ArenaView::fitting(log, 320, 240);
  (void)old_arena->render(buildArena(log, 0, s.robot, old_view), old_view);
  OffscreenArena arena(400, 300);
  old_arena.reset();
  const ArenaView view = ArenaView::fitting(log, 400, 300);
  const QImage image = arena.render(buildArena(log, 0, s.robot, view), view);
  const auto robot = view.toPixel(2.5, 0.0);
  EXPECT_TRUE(near(image.pixelColor(static_cast<int>(robot[0]), static_cast<int>(robot[1])), toColour(kRobotColour), 12))
      << image.pixelColor(static_cast<int>(robot[0]), static_cast<int>(robot[1])).name().toStdString();
  EXPECT_TRUE(near(image.pixelColor(2, 2), toColour(kBackground), 3));
  EXPECT_FALSE(arena.rendererName().empty());
}

// A resize keeps the context and draws the same scene at the new size, growing and shrinking.
TEST(OffscreenArenaTest, AResizedArenaDrawsAtItsNewSize) {
  RunLog log;
  const Scenario s = testing::loadPaperCase("circle-1");
  testing::simulate(s, &log);
  OffscreenArena arena(200, 150);
  for (const QSize size : {QSize(640, 400), QSize(120, 300), QSize(120, 300)}) {
    arena.resize(size.width(), size.height());
    EXPECT_EQ(arena.width(), size.width());
    EXPECT_EQ(arena.height(), size.height());
    const ArenaView view = ArenaView::fitting(log, size.width(), size.height());
    const QImage image = arena.render(buildArena(log, 0, s.robot, view), view);
    ASSERT_EQ(image.size(), size);
    const auto robot = view.toPixel(2.5, 0.0);
    EXPECT_TRUE(near(image.pixelColor(static_cast<int>(robot[0]), static_cast<int>(robot[1])), toColour(kRobotColour), 12))
        << size.width() << "x" << size.height();
    EXPECT_TRUE(near(image.pixelColor(size.width() - 2, size.height() - 2), toColour(kBackground), 3));
  }
  EXPECT_THROW(arena.resize(0, 10), std::runtime_error);
  EXPECT_EQ(arena.width(), 120) << "a refused size leaves the arena as it was";
}

// A view OSMesa cannot draw (here wider than its 16384 px) says why instead of throwing out of
// its paint event, and draws again once the size is back in range.
TEST(ImageArenaTest, AViewTooWideToDrawSaysSoAndRecovers) {
  RunLog log;
  const Scenario s = testing::loadPaperCase("circle-1");
  testing::simulate(s, &log);
  ImageArena view;
  view.setRun(std::make_shared<const RunLog>(log), s.robot);
  view.resize(300, 200);
  const QImage good = view.grab().toImage();
  EXPECT_FALSE(view.lastFrame().isNull());
  view.resize(17000, 200);
  const QImage refused = view.grab().toImage();  // must not throw
  EXPECT_EQ(refused.width(), 17000);
  EXPECT_EQ(refused.pixelColor(5, 5), view.palette().window().color()) << "the message, not a stale frame";
  view.resize(300, 200);
  const QImage again = view.grab().toImage();
  EXPECT_EQ(again, good);
}

}  // namespace
}  // namespace wmr::ui
