#pragma once
// What the window tests share: the paper's six cases as the window's built-ins, the curves of a
// figure, and a window with circle-1 on screen whose errors and questions are recorded instead
// of shown.

#include <memory>
#include <vector>

#include <QMessageBox>
#include <QStringList>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>

#include "main_window.hpp"
#include "plots/figure_widget.hpp"
#include "support/paper_cases.hpp"

namespace wmr::testing {

inline std::vector<Scenario> builtins() {
  std::vector<Scenario> out;
  for (const std::string& name : kPaperCaseNames) out.push_back(loadPaperCase(name));
  return out;
}

inline std::vector<QwtPlotCurve*> curvesOf(const ui::FigureWidget* f) {
  std::vector<QwtPlotCurve*> out;
  for (QwtPlotItem* item : f->plot()->itemList(QwtPlotItem::Rtti_PlotCurve)) out.push_back(static_cast<QwtPlotCurve*>(item));
  return out;
}

/// One window at a time, 1400 × 900, with its dialogs replaced by records.
class WindowFixture {
 public:
  ui::MainWindow& open() {
    errors.clear();
    questions.clear();
    answer = QMessageBox::Discard;
    window_ = std::make_unique<ui::MainWindow>(builtins(), "test", builtinRegistry());
    window_->setDialogHandlers([this](const QString& m) { errors << m; },
                               [this](const QString& q) {
                                 questions << q;
                                 return answer;
                               });
    window_->resize(1400, 900);
    window_->show();
    return *window_;
  }
  void close() {
    if (!window_) return;
    window_->setDialogHandlers([](const QString&) {}, [](const QString&) { return QMessageBox::Discard; });
    window_.reset();
  }
  ui::MainWindow* window() const { return window_.get(); }

  QStringList errors;     ///< what the window showed as errors
  QStringList questions;  ///< what it asked
  QMessageBox::StandardButton answer = QMessageBox::Discard;  ///< the answer to every question

 private:
  std::unique_ptr<ui::MainWindow> window_;
};

}  // namespace wmr::testing
