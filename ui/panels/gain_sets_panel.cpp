#include "panels/gain_sets_panel.hpp"

#include <algorithm>

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "control/parameters.hpp"

namespace wmr::ui {

namespace {
QString setTip(const GainSet& g, const Registry& registry) {
  QStringList gains;
  for (std::size_t i = 0; i < Gains::kCount; ++i)
    gains << QString::fromUtf8(kParameters[i].label.data(), static_cast<int>(kParameters[i].label.size())) + " = " +
                 QString::number(g.params.gains[i], 'g', 17);
  QString tip = QString::fromStdString(g.controller) + ": " + gains.join(", ");
  const std::shared_ptr<const ControllerType> type = registry.findController(g.controller);
  if ((type && type->fractional) || !(g.params.fractional == FractionalParams{}))
    tip += QString(", λ = %1, μ = %2").arg(g.params.fractional.lambda, 0, 'g', 17).arg(g.params.fractional.mu, 0, 'g', 17);
  if (!g.note.empty()) tip += "\n" + QString::fromStdString(g.note);
  return tip;
}
}  // namespace

GainSetsPanel::GainSetsPanel(const Registry& registry, QWidget* parent) : QWidget(parent), registry_(registry) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* title = new QLabel("<b>Gain sets</b>", this);
  title->setToolTip("Named gain sets: store the gains on the sliders, recall one exactly (with its controller); "
                    "they are saved with the session and can be exported to a file of their own");
  layout->addWidget(title);
  list_ = new QListWidget(this);
  list_->setMinimumHeight(90);
  list_->setToolTip("Double-click (or Return) applies a set; F2 or a click on the selected name renames it; hover "
                    "for the exact gains");
  // A double-click applies: renaming is F2 or a click on the selected row.
  list_->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::SelectedClicked);
  layout->addWidget(list_, 1);
  auto* store_row = new QHBoxLayout();
  name_ = new QLineEdit(this);
  name_->setPlaceholderText("name of the gains on the sliders");
  name_->setMaxLength(static_cast<int>(kMaxGainSetName));
  store_ = new QPushButton("Store", this);
  store_->setToolTip("Store the gains on the sliders under this name");
  store_row->addWidget(name_, 1);
  store_row->addWidget(store_);
  layout->addLayout(store_row);
  auto* buttons = new QGridLayout();  // two a row: the Gains dock stays inside a laptop's screen
  apply_ = new QPushButton("Apply", this);
  apply_->setToolTip("Put the selected set on the sliders (exactly), with its controller");
  delete_ = new QPushButton("Delete", this);
  import_ = new QPushButton("Import…", this);
  import_->setToolTip("Add the sets of a gain-set file (share/gain-sets/ has the tuned sets of docs/tuning.md)");
  export_ = new QPushButton("Export…", this);
  export_->setToolTip("Write every set to a gain-set file");
  buttons->addWidget(apply_, 0, 0);
  buttons->addWidget(delete_, 0, 1);
  buttons->addWidget(import_, 1, 0);
  buttons->addWidget(export_, 1, 1);
  layout->addLayout(buttons);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #b00000");
  layout->addWidget(message_);

  connect(store_, &QPushButton::clicked, this, &GainSetsPanel::storeRequested);
  connect(name_, &QLineEdit::returnPressed, this, &GainSetsPanel::storeRequested);
  connect(apply_, &QPushButton::clicked, this, [this] {
    if (selected() >= 0) Q_EMIT applyRequested(selected());
  });
  connect(list_, &QListWidget::itemActivated, this, [this] {
    if (selected() >= 0) Q_EMIT applyRequested(selected());
  });
  connect(delete_, &QPushButton::clicked, this, [this] {
    const int i = selected();
    if (i < 0) return;
    sets_.erase(sets_.begin() + i);
    rebuild();
    Q_EMIT changed();
  });
  connect(import_, &QPushButton::clicked, this, &GainSetsPanel::importRequested);
  connect(export_, &QPushButton::clicked, this, &GainSetsPanel::exportRequested);
  connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    // A rename: non-empty and unique, else the old name comes back.
    const int i = list_->row(item);
    if (i < 0 || i >= static_cast<int>(sets_.size())) return;
    const std::string name = item->text().trimmed().toStdString();
    const bool taken = nameTaken(name, &sets_[i]);
    if (name.empty() || taken || name.size() > kMaxGainSetName) {
      showMessage(name.empty() ? "a gain set needs a name" : QString("a set named '%1' exists already").arg(item->text()));
      const QSignalBlocker block(list_);
      item->setText(QString::fromStdString(sets_[i].name));
      return;
    }
    if (name == sets_[i].name) return;
    sets_[i].name = name;
    showMessage({});
    Q_EMIT changed();
  });
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) { apply_->setEnabled(row >= 0); });
  rebuild();
}

void GainSetsPanel::setSets(GainLibrary sets) {
  sets_ = std::move(sets);
  rebuild();
}

bool GainSetsPanel::store(GainSet set) {
  std::string name = name_->text().trimmed().toStdString();
  if (name.empty()) {
    for (std::size_t n = sets_.size() + 1;; ++n) {
      name = "set " + std::to_string(n);
      if (!nameTaken(name)) break;
    }
  }
  if (nameTaken(name)) {
    showMessage(QString("a set named '%1' exists already: choose another name").arg(QString::fromStdString(name)));
    return false;
  }
  if (sets_.size() >= kMaxGainSets) {
    showMessage(QString("at most %1 gain sets").arg(kMaxGainSets));
    return false;
  }
  set.name = name;
  sets_.push_back(std::move(set));
  name_->clear();
  showMessage({});
  rebuild();
  list_->setCurrentRow(static_cast<int>(sets_.size()) - 1);
  Q_EMIT changed();
  return true;
}

std::size_t GainSetsPanel::merge(const GainLibrary& more) {
  std::size_t added = 0;
  for (GainSet g : more) {
    if (sets_.size() >= kMaxGainSets) break;
    if (std::find(sets_.begin(), sets_.end(), g) != sets_.end()) continue;  // the same set: once
    const std::string base = g.name;
    for (int n = 2; nameTaken(g.name); ++n)
      g.name = base + " (" + std::to_string(n) + ")";
    sets_.push_back(std::move(g));
    ++added;
  }
  rebuild();
  if (added > 0) Q_EMIT changed();
  return added;
}

int GainSetsPanel::selected() const { return list_->currentRow(); }

void GainSetsPanel::rebuild() {
  const QSignalBlocker block(list_);
  const int row = list_->currentRow();
  list_->clear();
  for (const GainSet& g : sets_) {
    auto* item = new QListWidgetItem(QString::fromStdString(g.name), list_);
    item->setFlags(item->flags() | Qt::ItemIsEditable);
    item->setToolTip(setTip(g, registry_));
  }
  list_->setCurrentRow(std::min(row, list_->count() - 1));
  apply_->setEnabled(list_->currentRow() >= 0);
  delete_->setEnabled(!sets_.empty());
  export_->setEnabled(!sets_.empty());
}

void GainSetsPanel::showMessage(const QString& text) { message_->setText(text); }

bool GainSetsPanel::nameTaken(const std::string& name, const GainSet* except) const {
  return std::any_of(sets_.begin(), sets_.end(), [&](const GainSet& g) { return &g != except && g.name == name; });
}

}  // namespace wmr::ui
