#pragma once
// File → Export figures: which figure (all, one of the run's, the robot view, the PSO convergence
// when there is a tuning record), the formats, the size and the resolution. It only asks; the
// window renders and writes.

#include <QDialog>
#include <QString>

#include "plots/figure_set.hpp"

class QCheckBox;
class QComboBox;
class QSpinBox;

namespace wmr::ui {

class ExportFiguresDialog : public QDialog {
 public:
  explicit ExportFiguresDialog(bool has_tuning_record, QWidget* parent = nullptr);
  /// "all" or one figure's id (trajectory … lyapunov, robot, convergence).
  QString figure() const;
  FigureOptions options() const;
  /// The choices of the last export, kept whether it worked or not (a failed export asked them all
  /// again, PNG alone ticked).
  void setChoice(const QString& figure, const FigureOptions& options);

 private:
  QComboBox* which_;
  QCheckBox *png_, *svg_, *pdf_;
  QSpinBox *width_, *height_, *dpi_;
};

}  // namespace wmr::ui
