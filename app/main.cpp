// wmr-tuner: the one place that wires options to the runner.
//
// Exit codes: 0 success; 1 the report was written but some case diverged; 2 bad input or an
// I/O error (one line on stderr, nothing written); 130 Ctrl-C; 143 and 129 SIGTERM and SIGHUP
// (the output folder holds one whole run either way: io/output_folder.hpp).

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <thread>
#include <iostream>
#include <optional>
#include <set>
#include <stdexcept>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include <QApplication>
#include <QFont>
#include <QIcon>
#include <QImage>
#include <QSurfaceFormat>
#include <QTimer>

#include "main_window.hpp"
#include "common/demand.hpp"
#include "io/output_folder.hpp"
#include "io/session_io.hpp"

#include "command_line.hpp"
#include "headless_run.hpp"
#include "scenario_catalog.hpp"

namespace {

// A signal handler can reach only a global, and only a lock-free atomic is safe to touch there.
std::atomic<int> g_interrupts{0};    // SIGINT (Ctrl-C) seen so far
std::atomic<int> g_termination{0};   // SIGTERM or SIGHUP: its number
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void onSignal(int signo) {
  if (signo == SIGINT)
    g_interrupts.fetch_add(1);
  else
    g_termination.store(signo);
}

/// While it lives (a headless run), SIGINT, SIGTERM and SIGHUP are seen by a watcher that polls
/// the flags the handler sets. A first Ctrl-C during tuning or a comparison is a stop request:
/// the run ends cleanly with its best so far. Any other of them ends the process now, after
/// removing the output folder's temporaries (io/output_folder.hpp): the folder keeps the earlier
/// run's set, or the new one if it was already swapped in.
class SignalWatcher {
 public:
  explicit SignalWatcher(bool stoppable)
      : watcher_([this, stoppable](std::stop_token done) {
          while (!done.stop_requested()) {
            const int interrupts = g_interrupts.load();
            if (const int signo = g_termination.load(); signo != 0) end(128 + signo, "terminated");
            if (interrupts > 1 || (interrupts == 1 && !stoppable)) end(130, "interrupted");
            if (interrupts == 1 && !stop_.stop_requested()) stop_.request_stop();
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
          }
        }) {
    for (const int signo : {SIGINT, SIGTERM, SIGHUP}) std::signal(signo, onSignal);
  }
  ~SignalWatcher() {
    for (const int signo : {SIGINT, SIGTERM, SIGHUP}) std::signal(signo, SIG_DFL);
  }
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;
  std::stop_token token() const { return stop_.get_token(); }

 private:
  [[noreturn]] static void end(int code, const char* what) {
    wmr::abandonOutputWrites();
    std::fprintf(stderr, "wmr-tuner: %s; no temporary left, the output folder holds one whole run\n", what);
    std::fflush(stderr);
    std::_Exit(code);
  }
  std::stop_source stop_;
  std::jthread watcher_;  // last: stops and joins before stop_ goes
};

/// Qt's offscreen platform warns that it "does not support propagateSizeHints()" whenever a
/// dock widget is laid out: harmless there, and noise on stderr, so it alone is dropped.
QtMessageHandler g_default_handler = nullptr;
void filterQtMessages(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (message.contains("does not support propagateSizeHints")) return;
  if (g_default_handler) g_default_handler(type, context, message);
}

int fail(const std::string& message) {
  std::fprintf(stderr, "wmr-tuner: %s\n", message.c_str());
  return 2;
}

/// Set when the program chose the offscreen platform because there is no display.
bool g_no_display = false;

/// The desktop window. Startup files are checked first: a bad one is one line and exit code 2.
int runWindow(QApplication& app, const wmr::CommandLine& cl, const wmr::ScenarioCatalog& catalog) {
  using namespace wmr;
  if (g_no_display)
    return fail("no display to open the window on (DISPLAY is not set); use --headless for the report and figures, "
                "or run under xvfb-run");
  std::vector<Scenario> builtins = catalog.resolve("paper");
  // Each startup file is read once, here: a bad one is one line, before any window opens.
  std::string first_case = "circle-1";
  std::optional<Scenario> scenario_file;
  if (!cl.scenarios.empty()) {
    std::vector<Scenario> chosen = catalog.resolve(cl.scenarios.front());
    const bool builtin = std::any_of(builtins.begin(), builtins.end(),
                                     [&](const Scenario& s) { return s.name == cl.scenarios.front(); });
    if (builtin)
      first_case = cl.scenarios.front();
    else
      scenario_file = std::move(chosen.front());
  }
  std::optional<Session> session;
  if (!cl.session.empty()) session = loadSessionFile(cl.session);
  if (!cl.screenshot.empty()) {
    // Fail on an unwritable target now, not after the window has opened.
    writeFileAtomic(cl.screenshot, "");
    std::filesystem::remove(cl.screenshot);
  }
  ui::MainWindow window(std::move(builtins), WMR_VERSION, builtinRegistry(), first_case);
  if (scenario_file) window.openScenario(*scenario_file, QString::fromStdString(cl.scenarios.front()));
  if (session) window.openSession(*session, QString::fromStdString(cl.session));
  window.show();
  // After a crash or a kill, the work the last run had not saved is offered back (not in
  // screenshot mode, which must not ask anything nor touch the recovery file).
  if (cl.screenshot.empty()) QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
  int code = 0;
  if (!cl.screenshot.empty()) {
    window.setDialogHandlers([](const QString& m) { std::fprintf(stderr, "wmr-tuner: %s\n", m.toLocal8Bit().constData()); },
                             [](const QString&) { return QMessageBox::Discard; });
    QObject::connect(&window, &ui::MainWindow::runShown, &window, [&] {
      // Let the window settle (docks laid out, the GL view drawn) before the grab.
      QTimer::singleShot(400, &window, [&] {
        const QImage image = window.grab().toImage();
        if (image.isNull() || !image.save(QString::fromStdString(cl.screenshot), "PNG")) {
          std::fprintf(stderr, "wmr-tuner: %s: cannot write the screenshot\n", cl.screenshot.c_str());
          code = 2;
        }
        window.close();
        app.quit();
      });
    });
  }
  const int rc = app.exec();
  return code != 0 ? code : rc;
}

int run(QApplication& app) {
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
  if (!cl.headless) return runWindow(app, cl, catalog);

  // Ctrl-C stops tuning cleanly (the best so far still makes a report); SIGTERM, or Ctrl-C in a
  // plain run, ends it leaving no temporary behind.
  const SignalWatcher watcher(cl.tune || !cl.compare.empty());
  HeadlessRun headless(cl, catalog, WMR_VERSION, std::cout, std::cerr, isatty(fileno(stderr)) != 0);
  return headless.run(watcher.token());
}

}  // namespace

int main(int argc, char** argv) {
  // Only the window needs a display. For --headless (and --help, --version, --list-scenarios),
  // or when there is no display at all, choose Qt's offscreen platform before the application
  // exists, unless the caller chose one; without a display the window
  // mode then says so in one line instead of aborting.
  bool window_mode = true;
  for (int i = 1; i < argc; ++i)
    for (const char* flag : {"--headless", "-h", "--help", "-v", "--version", "--list-scenarios"})
      if (std::strcmp(argv[i], flag) == 0) window_mode = false;
  // A headless run's signals are caught from the start, so that one that arrives before the run's
  // watcher exists is still handled by it (SignalWatcher).
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--headless") == 0)
      for (const int signo : {SIGINT, SIGTERM, SIGHUP}) std::signal(signo, onSignal);
  const bool has_display = !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && (!window_mode || !has_display)) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    g_no_display = window_mode;
  }
  // The robot view's QOpenGLWidget needs a 3.3 core context, asked for before the application
  // exists.
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  QSurfaceFormat::setDefaultFormat(format);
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
  g_default_handler = qInstallMessageHandler(filterQtMessages);
  QApplication app(argc, argv);
  // One font everywhere, so that figures are the same on every machine.
  QApplication::setFont(QFont("DejaVu Sans", 10));
  QApplication::setWindowIcon(QIcon(":/icons/wmr-tuner.svg"));
  QCoreApplication::setApplicationName("wmr-tuner");
  QCoreApplication::setOrganizationName("wmr-tuner");
  QCoreApplication::setApplicationVersion(WMR_VERSION);
  try {
    return run(app);
  } catch (const wmr::InternalError& e) {
    std::fprintf(stderr, "wmr-tuner: %s\n", wmr::failureText(e).c_str());
    return 70;  // EX_SOFTWARE: a bug of this program, not a mistake in the input (exit 2)
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
