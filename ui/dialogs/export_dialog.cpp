#include "dialogs/export_dialog.hpp"

#include <algorithm>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QSpinBox>

#include "panels/number_box.hpp"
#include "plots/figure_widget.hpp"

namespace wmr::ui {

ExportFiguresDialog::ExportFiguresDialog(bool has_tuning_record, QWidget* parent) : QDialog(parent) {
  setWindowTitle("Export figures");
  auto* form = new QFormLayout(this);
  which_ = new QComboBox(this);
  which_->addItem("all", "all");
  for (const FigureSpec& spec : runFigures()) which_->addItem(spec.title, QString::fromStdString(spec.id));
  which_->addItem("Robot view", "robot");
  if (has_tuning_record) which_->addItem("PSO convergence", "convergence");
  png_ = new QCheckBox("PNG", this);
  svg_ = new QCheckBox("SVG", this);
  pdf_ = new QCheckBox("PDF", this);
  png_->setChecked(true);
  auto* formats = new QHBoxLayout();
  for (QCheckBox* c : {png_, svg_, pdf_}) formats->addWidget(c);
  const auto box = [this](int lo, int hi, int value, const QString& suffix) {
    auto* b = new IntegerBox(this);
    b->setRange(lo, hi);
    b->setValue(value);
    b->setSuffix(suffix);
    return b;
  };
  const RenderSettings defaults;
  width_ = box(100, 10000, defaults.size.width(), " px");
  height_ = box(100, 10000, defaults.size.height(), " px");
  dpi_ = box(50, 1200, defaults.dpi, " dpi");
  form->addRow("figure", which_);
  form->addRow("formats", formats);
  form->addRow("width", width_);
  form->addRow("height", height_);
  form->addRow("resolution", dpi_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

void ExportFiguresDialog::setChoice(const QString& figure, const FigureOptions& options) {
  if (const int i = which_->findData(figure); i >= 0) which_->setCurrentIndex(i);
  const auto has = [&](ImageFormat f) {
    return std::find(options.formats.begin(), options.formats.end(), f) != options.formats.end();
  };
  png_->setChecked(has(ImageFormat::Png));
  svg_->setChecked(has(ImageFormat::Svg));
  pdf_->setChecked(has(ImageFormat::Pdf));
  width_->setValue(options.render.size.width());
  height_->setValue(options.render.size.height());
  dpi_->setValue(options.render.dpi);
}

QString ExportFiguresDialog::figure() const { return which_->currentData().toString(); }

FigureOptions ExportFiguresDialog::options() const {
  FigureOptions options;
  options.formats.clear();
  if (png_->isChecked()) options.formats.push_back(ImageFormat::Png);
  if (svg_->isChecked()) options.formats.push_back(ImageFormat::Svg);
  if (pdf_->isChecked()) options.formats.push_back(ImageFormat::Pdf);
  options.render.size = QSize(width_->value(), height_->value());
  options.render.dpi = dpi_->value();
  return options;
}

}  // namespace wmr::ui
