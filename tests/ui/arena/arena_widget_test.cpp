// The robot view in a real window: needs an X server (ctest runs it under xvfb-run); on the
// offscreen platform QOpenGLWidget has no context, so the test is skipped there.

#include "arena/arena_widget.hpp"

#include <QElapsedTimer>
#include <QGuiApplication>
#include <QImage>
#include <gtest/gtest.h>

#include "support/paper_cases.hpp"

namespace wmr::ui {
namespace {

TEST(ArenaWidgetTest, WindowDrawsTheSameSceneWithTheRobotWhereItIs) {
  if (QGuiApplication::platformName() == "offscreen") GTEST_SKIP() << "needs an X server (run under xvfb-run)";
  auto log = std::make_shared<RunLog>();
  const Scenario s = testing::loadPaperCase("circle-1");
  testing::simulate(s, log.get());
  ArenaWidget widget;
  widget.resize(640, 480);
  widget.setRun(log, s.robot);
  widget.setSampleIndex(100);
  widget.show();
  QElapsedTimer timer;
  timer.start();
  while (!widget.isVisible() && timer.elapsed() < 5000) QCoreApplication::processEvents();
  const QImage image = widget.grabFramebuffer();
  ASSERT_FALSE(image.isNull());
  const ArenaView view = ArenaView::fitting(*log, image.width(), image.height());
  const Sample& at = log->samples[100];
  const auto p = view.toPixel(at.x, at.y);
  const QColor c = image.pixelColor(static_cast<int>(p[0]), static_cast<int>(p[1]));
  const QColor robot = QColor::fromRgbF(kRobotColour.r, kRobotColour.g, kRobotColour.b);
  EXPECT_LE(std::abs(c.red() - robot.red()) + std::abs(c.green() - robot.green()) + std::abs(c.blue() - robot.blue()), 30)
      << c.name().toStdString();
  const QColor corner = image.pixelColor(2, 2);
  EXPECT_GT(qGray(corner.rgb()), 200) << "background, not black";
}

}  // namespace
}  // namespace wmr::ui
