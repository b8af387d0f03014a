// wmr-tuner: the one place that wires options to the runner.
//
// Exit codes: 0 success; 1 the report was written but some case diverged; 2 bad input or an
// I/O error (one line on stderr, nothing half-written).

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <iostream>
#include <set>
#include <stdexcept>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include <QApplication>
#include <QFont>

#include "arena/offscreen_renderer.hpp"
#include "plots/figure_set.hpp"

#include "command_line.hpp"
#include "headless_report.hpp"
#include "scenario_catalog.hpp"

namespace {

// A signal handler can reach only a global, and only a lock-free atomic is safe to touch there.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onInterrupt(int) { g_interrupted.store(true); }

int fail(const std::string& message) {
  std::fprintf(stderr, "wmr-tuner: %s\n", message.c_str());
  return 2;
}

/// Renders every figure of the run into memory (nothing is written until the report is).
std::vector<wmr::ExtraFile> renderFigures(const std::vector<wmr::CaseResult>& results, const wmr::FigureRequest& request,
                                          wmr::ReportFigures& embedded) {
  using namespace wmr;
  ui::FigureOptions options;
  options.formats.clear();
  for (const std::string& f : request.formats)
    options.formats.push_back(f == "png" ? ui::ImageFormat::Png : f == "svg" ? ui::ImageFormat::Svg : ui::ImageFormat::Pdf);
  options.render.size = QSize(request.width_px, request.height_px);
  options.render.dpi = request.dpi;
  options.frames = request.frames;
  ui::OffscreenArena arena(request.width_px, request.height_px);
  std::vector<ExtraFile> files;
  const auto take = [&](std::vector<ui::FigureFile> figures, std::vector<std::string>& names) {
    for (ui::FigureFile& f : figures) {
      // report.md embeds the first format of each figure (PNG unless only SVG/PDF were asked for).
      if (f.name.size() > 4 && f.name.compare(f.name.size() - 3, 3, request.formats.front()) == 0 &&
          f.name.find("-frame-") == std::string::npos)
        names.push_back(f.name);
      files.push_back({std::move(f.name), f.bytes.toStdString()});
    }
  };
  for (std::size_t i = 0; i < results.size(); ++i) {
    embedded.per_case.emplace_back();
    take(ui::renderCaseFigures(results[i], options, arena), embedded.per_case.back());
    const auto& t = results[i].tuning;
    if (t && (i == 0 || results[i - 1].tuning != t)) take(ui::renderConvergence(*t, options), embedded.convergence);
  }
  return files;
}

int run(const QCoreApplication& app) {
  using namespace wmr;
  const CommandLine cl = parseCommandLine(app.arguments());
  if (cl.help) {
    std::cout << cl.help_text;
    return 0;
  }
  if (cl.version) {
    std::cout << "wmr-tuner " << WMR_VERSION << '\n';
    return 0;
  }
  const ScenarioCatalog catalog(app.applicationDirPath().toStdString());
  if (cl.list_scenarios) {
    for (const Scenario& s : catalog.all()) std::cout << s.name << "\t" << s.description << '\n';
    return 0;
  }
  if (!cl.headless) return fail("the desktop GUI is not part of this build yet; run with --headless (see --help)");

  std::vector<Scenario> scenarios;
  const std::vector<std::string> requested = cl.scenarios.empty() ? std::vector<std::string>{"paper"} : cl.scenarios;
  std::set<std::string> names;
  for (const std::string& r : requested) {
    for (Scenario& s : catalog.resolve(r)) {
      if (!names.insert(s.name).second)
        throw std::invalid_argument("--scenario: the case '" + s.name + "' is given twice");
      applyOverrides(s, cl.overrides);
      scenarios.push_back(std::move(s));
    }
  }
  std::vector<CaseResult> results;
  if (cl.tune.enabled) {
    // Ctrl-C stops the tuning cleanly: a watcher turns the flag into a stop request, and the
    // best gains so far still make a report.
    std::stop_source stop;
    std::signal(SIGINT, onInterrupt);
    std::jthread watcher([&stop](std::stop_token done) {
      while (!done.stop_requested()) {
        if (g_interrupted.load()) {
          stop.request_stop();
          return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    });
    results = tuneCases(scenarios, cl.tune, std::cerr, isatty(fileno(stderr)) != 0, stop.get_token());
    watcher.request_stop();
    watcher.join();
    std::signal(SIGINT, SIG_DFL);
  } else {
    for (const Scenario& s : scenarios) results.push_back(simulateCase(s));
  }
  ReportFigures embedded;
  const std::vector<ExtraFile> figures =
      cl.figures.enabled ? renderFigures(results, cl.figures, embedded) : std::vector<ExtraFile>{};
  const int code = writeHeadlessReport(results, cl.out_dir, WMR_VERSION, std::cout, figures, embedded);
  if (g_interrupted.load()) {
    std::fprintf(stderr, "wmr-tuner: interrupted; the report holds the best gains found so far\n");
    return 130;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  // This build has no window yet, so nothing needs a display: choose Qt's offscreen platform
  // before the application exists (STACK.md pitfall 9), unless the caller chose one.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  // Qt warns on every start when XDG_RUNTIME_DIR is unset (as for root in a container); give it
  // the private folder it would fall back to, so that stderr carries only our own lines.
  if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
    const std::string dir = "/tmp/runtime-" + std::to_string(::getuid());
    if (::mkdir(dir.c_str(), 0700) == 0 || errno == EEXIST) {
      struct stat st {};
      if (::stat(dir.c_str(), &st) == 0 && st.st_uid == ::getuid() && (st.st_mode & 0777) == 0700)
        qputenv("XDG_RUNTIME_DIR", QByteArray::fromStdString(dir));
    }
  }
  QApplication app(argc, argv);
  // One font everywhere, so that figures are the same on every machine (STACK.md pitfall 10).
  QApplication::setFont(QFont("DejaVu Sans", 10));
  QCoreApplication::setApplicationName("wmr-tuner");
  QCoreApplication::setApplicationVersion(WMR_VERSION);
  try {
    return run(app);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
