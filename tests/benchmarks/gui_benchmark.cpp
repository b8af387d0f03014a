// The window's responsiveness, measured on the real MainWindow (offscreen platform unless
// QT_QPA_PLATFORM says otherwise, e.g. xcb under xvfb-run):
//   1. slider → every plot replotted: from QSlider::setValue to MainWindow::runShown and the paint
//      events it left delivered (Qwt's replot schedules a canvas's paint), for circle-1 (20π s)
//      at T0 = 0.1 s, 0.01 s and 0.001 s;
//   2. the paper's PSO run (50 × 50), ten times in a row in one window: each run's wall time
//      against the same run headless (the core's call on a thread of its own, just before), the
//      GUI thread's CPU time during the run, the longest gap between two turns of the GUI event
//      loop (a 1 ms timer's ticks), and how often the convergence plot was redrawn;
//   2b. with the All cases dock in view: slider → the six cases' rows and trajectories too;
//   3. Stop → idle: from the Stop click to MainWindow::psoFinished;
//   4. with the Uncertainty panel on (64 robots, share/uncertainty/realistic.json): slider → the
//      nominal run shown (runShown) and → the population's band drawn in every plot (bandShown,
//      emitted after the plots have repainted with the band), at T0 = 0.1 s.
// Prints medians, p95 and maxima. --quick runs few repetitions (the ctest smoke run); --band runs
// measure 4 alone (WMR_BENCH_EVERY=1 prints every move), --pso measure 2 alone.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include <time.h>

#include <QApplication>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QElapsedTimer>
#include <QDockWidget>
#include <QFont>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>

#include "main_window.hpp"
#include "panels/cases_panel.hpp"
#include "panels/gains_panel.hpp"
#include "panels/pso_panel.hpp"
#include "panels/scenario_panel.hpp"
#include "panels/uncertainty_panel.hpp"
#include "support/paper_cases.hpp"
#include "support/qt_support.hpp"
#include "study/robust_tuning.hpp"

using namespace wmr;
using namespace wmr::ui;
using wmr::testing::waitFor;

namespace {

struct Stats {
  double median = 0, p95 = 0, max = 0;
};

Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5))]; };
  return {at(0.5), at(0.95), v.back()};
}

/// Qwt's replot() only schedules the canvases' paint (QWidget::update): the paint events the
/// window has posted are delivered here, so that a time includes the pixels, not just the data.
void paintNow() { QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents); }

int benchSlider(MainWindow& w, double sample_period, int moves) {
  // The RK4 step may not exceed T0: the default 10 ms step for T0 >= 10 ms, else T0 itself.
  w.scenarioPanel()->stepBox()->setValue(std::min(0.01, sample_period));
  w.scenarioPanel()->samplePeriodBox()->setValue(sample_period);
  if (!waitFor([&] { return w.currentResult() && w.currentResult()->scenario.simulation.sample_period_s == sample_period; }, 10000))
    return 1;
  const std::size_t samples = w.currentResult()->log.samples.size();
  QSlider* slider = w.gainsPanel()->slider(3);  // k1
  const int base = slider->value();
  std::vector<double> ms;
  QElapsedTimer clock;
  for (int i = 0; i < moves; ++i) {
    const std::size_t shown = w.runsShown();
    clock.start();
    slider->setValue(base + (i % 2 ? 40 : -40) + (i % 7));
    if (!waitFor([&] { return w.runsShown() > shown; }, 10000)) return 1;
    paintNow();
    ms.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
    QCoreApplication::processEvents();
  }
  const Stats s = stats(ms);
  std::printf("slider -> 6 plots replotted, circle-1 20pi s, T0 = %g s (%zu samples), %d moves: median %.2f ms, p95 %.2f ms, max %.2f ms\n",
              sample_period, samples, moves, s.median, s.p95, s.max);
  slider->setValue(base);
  return 0;
}

/// Slider → the case on screen and all six rows of the All cases dock (with their trajectories)
/// shown and painted, at T0 = 0.1 s.
int benchCases(MainWindow& w, int moves) {
  QDockWidget* dock = w.findChild<QDockWidget*>("dock-cases");
  dock->show();
  dock->raise();
  CasesPanel* cases = w.casesPanel();
  if (!waitFor([&] { return w.runs().casesActive(); }, 5000)) return 1;
  QSlider* slider = w.gainsPanel()->slider(3);  // k1
  const int base = slider->value();
  std::vector<double> ms;
  QElapsedTimer clock;
  for (int i = 0; i < moves; ++i) {
    const std::size_t runs = w.runsShown(), rows = cases->rowsShown();
    clock.start();
    slider->setValue(base + (i % 2 ? 40 : -40) + (i % 7));
    if (!waitFor([&] { return w.runsShown() > runs && cases->rowsShown() >= rows + 6; }, 10000)) return 1;
    const double before_paint = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
    paintNow();
    if (std::getenv("WMR_BENCH_EVERY")) std::printf("  move %d: shown %.1f ms, painted %.1f ms\n", i, before_paint, static_cast<double>(clock.nsecsElapsed()) * 1e-6);
    ms.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
    QCoreApplication::processEvents();
  }
  const Stats s = stats(ms);
  std::printf("slider -> 6 plots and the six-case table with its 6 trajectories replotted, T0 = 0.1 s, %d moves: median %.2f ms, "
              "p95 %.2f ms, max %.2f ms\n",
              moves, s.median, s.p95, s.max);
  slider->setValue(base);
  w.findChild<QDockWidget*>("dock-robot")->raise();
  return 0;
}

int benchBand(MainWindow& w, int moves) {
  w.uncertaintyPanel()->realisticButton()->click();
  if (!waitFor([&] { return w.bandsShown() > 0; }, 20000)) return 1;
  QSlider* slider = w.gainsPanel()->slider(3);  // k1
  const int base = slider->value();
  std::vector<double> nominal_ms, band_ms;
  QElapsedTimer clock;
  for (int i = 0; i < moves; ++i) {
    const std::size_t runs = w.runsShown(), bands = w.bandsShown();
    clock.start();
    slider->setValue(base + (i % 2 ? 40 : -40) + (i % 7));
    if (!waitFor([&] { return w.runsShown() > runs; }, 10000)) return 1;
    paintNow();
    nominal_ms.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
    if (!waitFor([&] { return w.bandsShown() > bands; }, 20000)) return 1;
    paintNow();
    band_ms.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
    QCoreApplication::processEvents();
  }
  const Stats n = stats(nominal_ms), b = stats(band_ms);
  if (std::getenv("WMR_BENCH_EVERY")) {
    for (std::size_t i = 0; i < band_ms.size(); ++i)
      std::printf("  move %zu: nominal %.1f, band drawn %.1f ms\n", i, nominal_ms[i], band_ms[i]);
  }
  std::printf("slider -> band of 64 sampled robots drawn, circle-1 T0 = 0.1 s, %d moves: nominal run shown median %.2f ms, "
              "p95 %.2f ms; band drawn median %.2f ms, p95 %.2f ms, max %.2f ms\n",
              moves, n.median, n.p95, b.median, b.p95, b.max);
  slider->setValue(base);
  w.uncertaintyPanel()->group()->setChecked(false);
  return 0;
}

/// CPU time of the calling thread, in ms.
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

/// The same tuning run without the window: the core's call on a thread of its own, as the
/// window's worker makes one (created by the GUI thread after it has drawn).
double headlessPsoMs(const Scenario& scenario, const TuningRequest& request) {
  double ms = 0;
  std::thread t([&] {
    QElapsedTimer clock;
    clock.start();
    const TuningRecord r = tuneUnderUncertainty({scenario}, request);
    ms = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
    if (r.result.history.empty()) ms = -1;
  });
  t.join();
  return ms;
}

int benchPso(MainWindow& w, int runs) {
  PsoPanel* pso = w.psoPanel();
  pso->particlesBox()->setValue(50);
  pso->iterationsBox()->setValue(50);
  // The window's case as its boxes and sliders left it, once its run is on screen.
  if (!waitFor([&] {
        const CaseRunPtr r = w.currentResult();
        return r && r->scenario.simulation.sample_period_s == 0.1 && r->scenario.simulation.step_s == 0.01 &&
               r->scenario.gains == w.gainsPanel()->params().gains;
      }, 10000))
    return 1;
  const Scenario scenario = w.currentResult()->scenario;
  std::vector<double> gaps, walls, rates, ratios, gui_cpu;
  for (int r = 0; r < runs; ++r) {
    const double headless_ms = headlessPsoMs(scenario, pso->request());
    if (headless_ms < 0) return 1;
    QElapsedTimer tick;
    double max_gap = 0;
    QTimer probe;
    probe.setInterval(1);
    QObject::connect(&probe, &QTimer::timeout, [&] {
      max_gap = std::max(max_gap, static_cast<double>(tick.nsecsElapsed()) * 1e-6);
      tick.restart();
    });
    const std::size_t draws_before = w.tuningDraws();
    bool done = false;
    const auto c = QObject::connect(&w, &MainWindow::psoFinished, [&] { done = true; });
    QElapsedTimer wall;
    const double cpu_before = threadCpuMs();
    wall.start();
    tick.start();
    probe.start();
    pso->startButton()->click();
    if (!waitFor([&] { return done; }, 60000)) return 1;
    probe.stop();
    const double cpu_ms = threadCpuMs() - cpu_before;
    QObject::disconnect(c);
    const double ms = static_cast<double>(wall.nsecsElapsed()) * 1e-6;
    const double draws = static_cast<double>(w.tuningDraws() - draws_before);
    if (r == 0 && w.tuningRecord()->result.best_fitness != tuneUnderUncertainty({scenario}, pso->request()).result.best_fitness) {
      std::fprintf(stderr, "the window's run (best %.17g) and the headless run differ: not the same work\n",
                   w.tuningRecord()->result.best_fitness);
      return 1;
    }
    gaps.push_back(max_gap);
    walls.push_back(ms);
    rates.push_back(draws / (ms * 1e-3));
    ratios.push_back(ms / headless_ms);
    gui_cpu.push_back(cpu_ms);
    std::printf("  PSO run %d: window %.0f ms, headless %.0f ms (%.2fx), GUI thread CPU %.0f ms, longest event-loop gap %.1f ms, "
                "%.0f convergence redraws (%.0f per second)\n",
                r + 1, ms, headless_ms, ms / headless_ms, cpu_ms, max_gap, draws, draws / (ms * 1e-3));
  }
  const Stats g = stats(gaps), t = stats(walls), d = stats(rates), q = stats(ratios), cpu = stats(gui_cpu);
  std::printf("paper PSO run (50 x 50) with the window open, %d runs in a row: wall median %.0f ms; window/headless median %.2fx, "
              "max %.2fx; GUI thread CPU median %.0f ms, max %.0f ms; longest GUI gap median %.1f ms, max %.1f ms; "
              "convergence redraws median %.0f/s\n",
              runs, t.median, q.median, q.max, cpu.median, cpu.max, g.median, g.max, d.median);
  return 0;
}

int benchStop(MainWindow& w, int runs) {
  PsoPanel* pso = w.psoPanel();
  pso->iterationsBox()->setValue(100000);
  std::vector<double> ms;
  for (int r = 0; r < runs; ++r) {
    bool done = false;
    const auto c = QObject::connect(&w, &MainWindow::psoFinished, [&] { done = true; });
    pso->startButton()->click();
    if (!waitFor([&] { return w.tuningDraws() > 0 && pso->stopButton()->isEnabled(); }, 10000)) return 1;
    QElapsedTimer settle;
    settle.start();
    waitFor([&] { return settle.elapsed() > 150; }, 1000);  // mid-run
    QElapsedTimer clock;
    clock.start();
    pso->stopButton()->click();
    if (!waitFor([&] { return done; }, 10000)) return 1;
    ms.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
    QObject::disconnect(c);
  }
  const Stats s = stats(ms);
  std::printf("Stop -> PSO idle (psoFinished on the GUI thread), %d runs: median %.1f ms, max %.1f ms\n", runs, s.median, s.max);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const bool band_only = argc > 1 && std::strcmp(argv[1], "--band") == 0;  // measure 4 alone
  const bool pso_only = argc > 1 && std::strcmp(argv[1], "--pso") == 0;    // measure 2 alone
  testing::prepareQtApplication();
  QTemporaryDir config;
  qputenv("XDG_CONFIG_HOME", config.path().toLocal8Bit());
  QApplication app(argc, argv);
  QApplication::setFont(QFont("DejaVu Sans", 10));
  std::vector<Scenario> builtins;
  for (const std::string& name : testing::kPaperCaseNames) builtins.push_back(testing::loadPaperCase(name));
  MainWindow w(builtins, "bench", builtinRegistry());
  w.setDialogHandlers([](const QString& m) { std::fprintf(stderr, "error: %s\n", m.toLocal8Bit().constData()); },
                      [](const QString&) { return QMessageBox::Discard; });
  w.resize(1400, 900);
  w.show();
  if (!waitFor([&] { return w.currentResult() != nullptr; }, 10000)) return 1;
  // Let the first paint of the whole window (and the robot view's GL context) happen before the
  // first measured move: a user cannot move a slider before the window is drawn.
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 300) QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  std::printf("platform %s\n", QGuiApplication::platformName().toLocal8Bit().constData());
  if (band_only) return benchBand(w, 100);
  if (pso_only) return benchPso(w, 10);
  if (argc > 1 && std::strcmp(argv[1], "--slider") == 0) {  // measure 1 alone, or at one T0
    if (argc > 2) return benchSlider(w, std::atof(argv[2]), 100);
    if (std::getenv("WMR_BENCH_CASES")) return benchCases(w, 200);
    int rc = benchSlider(w, 0.1, 200);
    rc |= benchSlider(w, 0.01, 100);
    return rc | benchSlider(w, 0.001, 100);
  }
  int rc = benchSlider(w, 0.1, quick ? 10 : 200);
  rc |= benchSlider(w, 0.01, quick ? 5 : 100);
  rc |= benchSlider(w, 0.001, quick ? 3 : 100);
  w.scenarioPanel()->samplePeriodBox()->setValue(0.1);
  w.scenarioPanel()->stepBox()->setValue(0.01);
  rc |= benchCases(w, quick ? 5 : 200);
  rc |= benchPso(w, quick ? 2 : 10);
  rc |= benchStop(w, quick ? 2 : 10);
  rc |= benchBand(w, quick ? 5 : 100);
  return rc;
}
