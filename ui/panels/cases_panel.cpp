#include "panels/cases_panel.hpp"

#include <QFont>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "common/demand.hpp"
#include "plots/figure_set.hpp"
#include "plots/figure_widget.hpp"

namespace wmr::ui {

CasesPanel::CasesPanel(std::vector<Scenario> cases, QWidget* parent) : QWidget(parent), cases_(std::move(cases)) {
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel("The gains on the sliders on every built-in case (each with its own robot, reference, "
                           "start, timing and plant), live.", this);
  intro->setWordWrap(true);
  intro->setStyleSheet("color: grey");
  layout->addWidget(intro);
  const int rows = static_cast<int>(cases_.size());
  table_ = new QTableWidget(rows, kColumns, this);
  table_->setHorizontalHeaderLabels({"MSE x", "MSE y", "MSE θ", "ITAE", "|v| max", "|ω| max", "status"});
  QStringList names;
  for (const Scenario& s : cases_) names << QString::fromStdString(s.name);
  table_->setVerticalHeaderLabels(names);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  // "div. 0.3 s" whole: the status takes its contents' width, the scores share the rest.
  table_->horizontalHeader()->setSectionResizeMode(kStatus, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setMinimumSectionSize(30);
  table_->setFont(QFont("DejaVu Sans", 8));
  table_->setWordWrap(false);
  table_->setToolTip("MSE x, y [m²], θ [rad²], ITAE and the peaks |v| [m/s], |ω| [rad/s] of each case run with "
                     "the gains on the sliders (docs/model.md §7); green where a case's MSE is at or below the "
                     "paper's, dark red above; a diverged case says when");
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < kColumns; ++c) {
      auto* item = new QTableWidgetItem("…");
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
  table_->setFixedHeight(table_->verticalHeader()->length() + table_->horizontalHeader()->height() + 4);
  layout->addWidget(table_);

  auto* grid = new QGridLayout();
  const FigureSpec& spec = runFigures().front();  // the trajectory
  for (int r = 0; r < rows; ++r) {
    auto* f = new FigureWidget(spec, this);
    f->setCompact();
    f->setMinimumSize(120, 110);
    f->setToolTip(names[r]);
    auto* name = new QLabel(names[r], this);
    name->setAlignment(Qt::AlignCenter);
    auto* cell = new QVBoxLayout();
    cell->addWidget(name);
    cell->addWidget(f, 1);
    grid->addLayout(cell, r / 3, r % 3);
    trajectories_.push_back(f);
  }
  layout->addLayout(grid, 1);

  results_.resize(cases_.size());
}

QString CasesPanel::cellText(double value) { return compactScore(value); }

void CasesPanel::showFailure(int row, const QString& message) {
  table_->item(row, kStatus)->setText("not run");
  table_->item(row, kStatus)->setToolTip(message);
}

void CasesPanel::showResult(int row, const CaseRunPtr& result) {
  results_[static_cast<std::size_t>(row)] = result;
  const RunSummary& r = result->summary;
  const bool ok = r.status == RunStatus::Ok;
  const double values[] = {r.metrics.mse_x, r.metrics.mse_y, r.metrics.mse_theta, r.metrics.itae, r.metrics.peak_v,
                           r.metrics.peak_omega};
  const std::optional<ChannelValues>& paper = result->scenario.paper_mse;
  for (int c = 0; c <= kPeakOmega; ++c) {
    QTableWidgetItem* item = table_->item(row, c);
    item->setText(!ok ? QString("–") : cellText(values[c]));
    item->setToolTip(ok ? QString::number(values[c], 'g', 17) : QString());
    item->setData(Qt::ForegroundRole, QVariant());
    if (ok && paper && c <= kMseTheta) {
      const double theirs = (*paper)[static_cast<std::size_t>(c)];  // kMseX … kMseTheta are channels 0 … 2
      item->setForeground(paperComparisonColour(values[c], theirs));
      item->setToolTip(QString("%1; the paper's MSE: %2").arg(values[c], 0, 'g', 17).arg(theirs, 0, 'e', 3));
    }
  }
  QTableWidgetItem* status = table_->item(row, kStatus);
  status->setText(ok ? "ok" : QString("div. %1 s").arg(r.diverged_at_s.value_or(0.0), 0, 'f', 1));
  status->setForeground(ok ? QColor(Qt::black) : QColor(170, 30, 30));
  status->setToolTip(ok ? QString() : QString("diverged at t = %1 s: no scores").arg(r.diverged_at_s.value_or(0.0), 0, 'f', 2));
  trajectories_[static_cast<std::size_t>(row)]->setRun(logOf(result));
  ++rows_shown_;
  Q_EMIT rowShown(row);
}

}  // namespace wmr::ui
